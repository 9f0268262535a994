#include "bench/vision_sets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace drillcal::bench {
namespace {

constexpr int kWidth = 1600, kHeight = 1200;

struct Conditions {
  double noise = 2, blur = 1.0, gradient = 0, vignetting = 0;
  double r_min = 30, r_max = 40;
  double min_axis_ratio = 1.0, max_axis_ratio = 1.0;  // b / a of the holes (1: circles)
  // Issue 14 conditions (off by default; the old sets draw the same random numbers as before).
  bool saturated = false;  // plate 300-360 and holes -80..-40 before clipping at 0 / 255
  double gamma = 1.0;
  int jpeg_quality = 0;
  int highlights = 0;       // specular spots per image, near (not on) the holes
  bool rings = false;       // chamfer (grey between hole and plate) or burr (brighter) rings
  bool text = false;        // a label beside every hole ("P1".."P5", with round glyphs)
  bool anamorphic = false;  // half-height frame: y squeezed by 2
};

// Uniform double in [lo, hi) from a 64-bit engine (portable, unlike
// std::uniform_real_distribution).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// The real-image conditions of issue 14 on a plate's holes (before the distractor is added).
void ApplyIssue14(std::mt19937_64& rng, const Conditions& c, RenderSpec& s, double r) {
  s.gamma = c.gamma;
  s.jpeg_quality = c.jpeg_quality;
  if (c.saturated) {
    s.background = Uniform(rng, 300, 360);
    for (RenderHole& h : s.holes) h.grey = Uniform(rng, -80, -40);
  }
  if (c.rings) {
    const bool burr = rng() % 2 == 1;
    const double w = Uniform(rng, 2.0, 5.0);
    for (RenderHole& h : s.holes) {
      h.ring_width_px = w;
      h.ring_grey = burr ? s.background + Uniform(rng, 30, 50)
                         : h.grey + Uniform(rng, 0.4, 0.6) * (s.background - h.grey);
    }
  }
  if (c.text) {
    const char* labels[] = {"P1", "P2 O8", "P3", "P4 D10", "P5 B0"};
    for (size_t k = 0; k < s.holes.size(); ++k) {
      const RenderHole& h = s.holes[k];
      RenderText t;
      t.text = labels[k % 5];
      t.scale = Uniform(rng, 1.4, 2.2);
      t.thickness = 3 + static_cast<int>(rng() % 3);
      t.grey = h.grey + Uniform(rng, -5, 5);
      // Right of the hole, clear of its edge; to its left when the text would leave the image.
      const double gap = std::max(h.a_px, h.b_px) + 14;
      const double width = 22.0 * t.scale * t.text.size();
      const double x = h.centre_px.x() + gap + width < s.width - 5 ? h.centre_px.x() + gap
                                                                   : h.centre_px.x() - gap - width;
      t.origin_px = {x, h.centre_px.y() + 11 * t.scale};
      s.texts.push_back(t);
    }
  }
  for (int k = 0; k < c.highlights; ++k) {
    // Beside a random hole, on the plate, clear of its edge band.
    const RenderHole& h = s.holes[rng() % s.holes.size()];
    RenderHighlight g;
    g.sigma_px = Uniform(rng, 6, 14);
    g.amplitude = Uniform(rng, 60, 120);
    const double dir = Uniform(rng, 0, 2 * std::numbers::pi);
    const double dist = std::max(h.a_px, h.b_px) + 3.0 * g.sigma_px + Uniform(rng, 5, 40);
    g.centre_px = h.centre_px + dist * Eigen::Vector2d(std::cos(dir), std::sin(dir));
    s.highlights.push_back(g);
  }
  if (c.anamorphic) {
    // A half-height frame of the same scene: y squeezed by 2, circles become ellipses b/a 0.5.
    for (RenderHole& h : s.holes) {
      h.centre_px.y() = 0.5 * h.centre_px.y() + 0.25 * s.height;
      h.b_px *= 0.5;
      h.angle_deg = 0;
    }
  }
}

// The paper's five-hole cross (10 mm spacing) at a random scale, rotation and position, plus one
// hole cut by a random image border as a distractor.
BenchImage MakePlate(std::mt19937_64& rng, const Conditions& c, bool with_holes) {
  BenchImage im;
  RenderSpec& s = im.spec;
  s.width = kWidth;
  s.height = kHeight;
  s.background = Uniform(rng, 165, 200);
  s.blur_sigma_px = c.blur;
  s.noise_sigma = c.noise;
  s.gradient_fraction = c.gradient;
  s.gradient_direction_deg = Uniform(rng, 0, 360);
  s.vignetting = c.vignetting;
  s.seed = rng();
  if (!with_holes) return im;
  const double scale = Uniform(rng, 40, 50);  // px/mm
  const double rot = Uniform(rng, 0, 2 * std::numbers::pi);
  const double r = Uniform(rng, c.r_min, c.r_max);
  const double ratio = Uniform(rng, c.min_axis_ratio, c.max_axis_ratio);
  const double tilt_dir = Uniform(rng, 0, 180);
  const double grey = Uniform(rng, 25, 60);
  // Plate origin such that every hole and its blurred edge stay inside with a margin.
  const double half = 10 * scale * std::max(std::abs(std::cos(rot)), std::abs(std::sin(rot)));
  const double margin = r / std::sqrt(ratio) + 15;
  const double ox = Uniform(rng, margin + half, kWidth - 1 - margin - half);
  const double oy = Uniform(rng, margin + half, kHeight - 1 - margin - half);
  const Eigen::Vector2d plate_mm[5] = {{0, 0}, {-10, 0}, {0, -10}, {0, 10}, {10, 0}};
  for (const Eigen::Vector2d& p : plate_mm) {
    // Tilted view: the same foreshortening for every hole of the plate.
    const double a = r / std::sqrt(ratio), b = r * std::sqrt(ratio);
    const Eigen::Vector2d q(ox + scale * (std::cos(rot) * p.x() - std::sin(rot) * p.y()),
                            oy + scale * (std::sin(rot) * p.x() + std::cos(rot) * p.y()));
    s.holes.push_back({q, a, b, tilt_dir, grey + Uniform(rng, -5, 5)});
    im.complete.push_back(true);
  }
  ApplyIssue14(rng, c, s, r);
  // Distractor: a hole of the same size whose centre lies within +-0.6 r of a random border.
  for (int tries = 0; tries < 50; ++tries) {
    const int side = static_cast<int>(rng() % 4);
    const double along = Uniform(rng, 0.1, 0.9), off = Uniform(rng, -0.6, 0.6) * r;
    const Eigen::Vector2d q = side == 0   ? Eigen::Vector2d(off, along * kHeight)
                              : side == 1 ? Eigen::Vector2d(kWidth - 1 - off, along * kHeight)
                              : side == 2 ? Eigen::Vector2d(along * kWidth, off)
                                          : Eigen::Vector2d(along * kWidth, kHeight - 1 - off);
    const bool clear = std::all_of(s.holes.begin(), s.holes.end(), [&](const RenderHole& h) {
      return (h.centre_px - q).norm() > 2 * std::max(h.a_px, h.b_px) + r + 10;
    });
    if (!clear) continue;
    s.holes.push_back({q, r, r, 0, grey});
    im.complete.push_back(false);
    break;
  }
  return im;
}

BenchSet MakeSet(const std::string& name, const std::string& description, int n,
                 std::mt19937_64& rng, const Conditions& c, bool with_holes, double opt_min_r,
                 double opt_max_r) {
  BenchSet set;
  set.issue14 = c.saturated || c.gamma != 1.0 || c.jpeg_quality > 0 || c.highlights > 0 ||
                c.rings || c.text || c.anamorphic || c.blur < 0.5;
  set.name = name;
  set.description = description;
  set.options.min_radius_px = opt_min_r;
  set.options.max_radius_px = opt_max_r;
  for (int i = 0; i < n; ++i) set.images.push_back(MakePlate(rng, c, with_holes));
  return set;
}

}  // namespace

std::vector<BenchSet> MakeBenchSets(int plates, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<BenchSet> sets;
  Conditions clean;
  sets.push_back(
      MakeSet("clean", "noise 2, blur 1.0, r 30-40 px", plates, rng, clean, true, 20, 50));
  Conditions hard;
  hard.noise = 8;
  hard.blur = 1.6;
  hard.gradient = 0.35;
  hard.vignetting = 0.2;
  sets.push_back(MakeSet("hard", "noise 8, blur 1.6, 35 % gradient, 20 % vignetting, r 30-40 px",
                         plates, rng, hard, true, 20, 50));
  Conditions small;
  small.r_min = 10;
  small.r_max = 14;
  sets.push_back(
      MakeSet("small", "noise 2, blur 1.0, r 10-14 px", plates, rng, small, true, 6, 20));
  Conditions tilted;
  tilted.min_axis_ratio = 0.75;
  tilted.max_axis_ratio = 0.95;
  sets.push_back(MakeSet("tilted", "noise 2, blur 1.0, ellipses b/a 0.75-0.95, r 30-40 px", plates,
                         rng, tilted, true, 20, 50));
  const int empties = std::max(2, plates / 2);
  BenchSet empty = MakeSet("empty", "no hole: half clean, half hard conditions", empties / 2, rng,
                           clean, false, 6, 50);
  BenchSet empty_hard = MakeSet("empty", "", empties - empties / 2, rng, hard, false, 6, 50);
  empty.images.insert(empty.images.end(), empty_hard.images.begin(), empty_hard.images.end());
  sets.push_back(empty);

  // Issue 14: what real optics, surfaces and other people's images do.
  Conditions crisp;
  crisp.blur = 0.3;
  crisp.saturated = true;
  sets.push_back(MakeSet("crisp", "plate 300-360, holes -80..-40, clipped at 255 / 0, blur 0.3",
                         plates, rng, crisp, true, 20, 50));
  // The bound models the clipping (censored Gaussian pixels: docs/VISION.md, "Cramer-Rao bound").
  Conditions sharp;
  sharp.blur = 0.2;
  sets.push_back(MakeSet("blur0.2", "noise 2, blur 0.2 (edges sharper than a pixel), r 30-40 px",
                         plates, rng, sharp, true, 20, 50));
  Conditions gamma;
  gamma.gamma = 2.2;
  sets.push_back(
      MakeSet("gamma", "noise 2, blur 1.0, gamma 2.2 encoding", plates, rng, gamma, true, 20, 50));
  sets.back().crb_applies = false;
  sets.back().crb_note = "gamma-encoded";
  for (int q : {75, 50}) {
    Conditions jpeg;
    jpeg.jpeg_quality = q;
    sets.push_back(MakeSet("jpeg" + std::to_string(q),
                           "noise 2, blur 1.0, JPEG quality " + std::to_string(q), plates, rng,
                           jpeg, true, 20, 50));
    sets.back().crb_applies = false;
    sets.back().crb_note = "JPEG error is not white Gaussian noise";
  }
  Conditions spec;
  spec.highlights = 3;
  sets.push_back(MakeSet("specular",
                         "noise 2, blur 1.0, 3 specular spots (sigma 6-14, +60-120 grey)", plates,
                         rng, spec, true, 20, 50));
  Conditions ring;
  ring.rings = true;
  sets.push_back(MakeSet("ring", "noise 2, blur 1.0, chamfer or burr ring 2-5 px at every hole",
                         plates, rng, ring, true, 20, 50));
  sets.back().crb_applies = false;
  sets.back().crb_note = "the bound's model has no ring";
  Conditions text;
  text.text = true;
  sets.push_back(MakeSet("text", "noise 2, blur 1.0, a label (P1, O8, D10, B0) beside every hole",
                         plates, rng, text, true, 12, 50));
  Conditions ana;
  ana.anamorphic = true;
  BenchSet anaset = MakeSet("anamorphic", "noise 2, blur 1.0, half-height frame (b/a 0.5)", plates,
                            rng, ana, true, 12, 50);
  anaset.options.min_axis_ratio = 0.4;
  sets.push_back(anaset);
  return sets;
}

}  // namespace drillcal::bench
