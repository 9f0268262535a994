// bench_vision: accuracy, robustness and speed of drillcal's hole detector against
// cv::HoughCircles and threshold + contour + cv::fitEllipse on the same seeded synthetic plates
// (docs/VISION.md, "Benchmark"). Not part of CI's pass/fail.
//
//   build/bin/bench_vision [--plates N] [--seed S] [--repeat K] [--sets A,B] [--quick]
#include "core/vision/cramer_rao.h"
#include "core/vision/hole_detector.h"
#include "core/vision/render.h"

#include "bench/vision_sets.h"
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

// A centre (and its standard uncertainty, 0 when the method gives none), image px.
struct Found {
  Eigen::Vector2d c;
  double sigma = 0;
};

using Method = std::function<std::vector<Found>(const cv::Mat&, const HoleDetectorOptions&)>;

std::vector<Found> RunDrillcal(const cv::Mat& img, const HoleDetectorOptions& o) {
  std::vector<Found> out;
  auto r = DetectHoles(img, o);
  if (!r) {
    std::fprintf(stderr, "bench_vision: %s\n", r.error().message.c_str());
    std::exit(1);
  }
  for (const DetectedHole& h : r->holes) out.push_back({h.centre_px, h.sigma_px});
  return out;
}

// The usual HoughCircles pipeline: Gaussian pre-blur, HOUGH_GRADIENT at full resolution.
std::vector<Found> RunHough(const cv::Mat& img, const HoleDetectorOptions& o) {
  cv::Mat blurred;
  cv::GaussianBlur(img, blurred, cv::Size(0, 0), 1.5);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(blurred, circles, cv::HOUGH_GRADIENT, 1.0, 2.0 * o.min_radius_px, 100, 40,
                   static_cast<int>(o.min_radius_px), static_cast<int>(o.max_radius_px));
  std::vector<Found> out;
  for (const cv::Vec3f& c : circles) out.push_back({{c[0], c[1]}});
  return out;
}

// Otsu threshold, external contours, size / border / shape filters, cv::fitEllipse on the outline.
std::vector<Found> RunContourEllipse(const cv::Mat& img, const HoleDetectorOptions& o) {
  cv::Mat bin;
  cv::threshold(img, bin, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bin, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<Found> out;
  const double amin = 0.5 * M_PI * o.min_radius_px * o.min_radius_px,
               amax = 1.5 * M_PI * o.max_radius_px * o.max_radius_px;
  for (const auto& ct : contours) {
    if (ct.size() < 6) continue;
    const double area = cv::contourArea(ct);
    if (area < amin || area > amax) continue;
    const cv::Rect box = cv::boundingRect(ct);
    if (box.x <= 0 || box.y <= 0 || box.x + box.width >= img.cols || box.y + box.height >= img.rows)
      continue;
    const cv::RotatedRect e = cv::fitEllipse(ct);
    const double a = 0.5 * std::max(e.size.width, e.size.height),
                 b = 0.5 * std::min(e.size.width, e.size.height);
    if (!(b > 0) || b / a < 0.5) continue;
    const double fill = area / (M_PI * a * b);
    if (fill < 0.8 || fill > 1.2) continue;
    out.push_back({{e.center.x, e.center.y}});
  }
  return out;
}

struct Stats {
  int truth = 0, matched = 0, misses = 0, false_det = 0, frames = 0;
  double sum_e2 = 0, max_e = 0, sum_s2 = 0, sum_z2 = 0, sum_crb = 0;
  double sum_crb_g = 0;  // the bound with the local gain slopes estimated (CRB_g)
  double total_ms = 0, total_cpu_ms = 0;
  double worst_vs_hough = 0;  // largest per-frame time / HoughCircles' time on the same frame
  bool has_sigma = true;
};

double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

// CPU time of the whole process (all threads), ms.
double CpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

std::string Cell(double v, const char* fmt, bool ok = true) {
  if (!ok || !std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) {
  using namespace drillcal;
  using namespace drillcal::bench;
  int plates = 20, repeat = 10;
  uint64_t seed = 20261212;
  std::string only;  // ",name,name," or empty: every set
  for (int i = 1; i < argc; ++i) {
    auto next = [&](const char* what) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_vision: %s needs a value\n", what);
        std::exit(2);
      }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--plates")) {
      plates = std::atoi(next("--plates"));
    } else if (!std::strcmp(argv[i], "--seed")) {
      seed = std::strtoull(next("--seed"), nullptr, 10);
    } else if (!std::strcmp(argv[i], "--repeat")) {
      repeat = std::atoi(next("--repeat"));
    } else if (!std::strcmp(argv[i], "--sets")) {
      only = std::string(",") + next("--sets") + ",";
    } else if (!std::strcmp(argv[i], "--quick")) {
      plates = 2;
      repeat = 1;
    } else {
      std::fprintf(
          stderr,
          "usage: bench_vision [--plates N] [--seed S] [--repeat K] [--sets A,B] [--quick]\n");
      return 2;
    }
  }
  if (plates < 1 || repeat < 1) {
    std::fprintf(stderr, "bench_vision: --plates and --repeat must be >= 1\n");
    return 2;
  }
  const std::vector<std::pair<std::string, Method>> methods = {
      {"drillcal", RunDrillcal},
      {"HoughCircles", RunHough},
      {"contour+fitEllipse", RunContourEllipse}};
  std::printf(
      "bench_vision: %d plates per set, seed %llu, 1600x1200 px, best of %d timed runs per frame\n",
      plates, static_cast<unsigned long long>(seed), repeat);
  std::printf(
      "errors are radial |detected - true| in px; CRB = radial Cramer-Rao bound sqrt(var x + var "
      "y) of the\n"
      "image model; sigma ratio = RMS per-coordinate error / RMS reported sigma (1 = calibrated);\n"
      "z = RMS of error / sigma per coordinate; speed = HoughCircles ms / method ms (wall clock, "
      "best of the\n"
      "timed runs); cpu ms = process CPU time of the best run (all threads)\n\n");
  bool all_targets = true;
  double worst_ratio = 0;
  std::vector<std::string> failed;
  for (const BenchSet& set : MakeBenchSets(plates, seed)) {
    if (!only.empty() && only.find("," + set.name + ",") == std::string::npos) continue;
    std::vector<Stats> st(methods.size());
    for (size_t m = 0; m < methods.size(); ++m) st[m].has_sigma = m == 0;
    for (const BenchImage& bi : set.images) {
      auto rendered = RenderHoleImage(bi.spec);
      if (!rendered) {
        std::fprintf(stderr, "bench_vision: %s\n", rendered.error().message.c_str());
        return 1;
      }
      const cv::Mat& img = *rendered;
      std::vector<double> crb(bi.spec.holes.size(), 0), crb_g(bi.spec.holes.size(), 0);
      for (size_t k = 0; k < bi.spec.holes.size(); ++k) {
        if (!bi.complete[k] || !set.crb_applies) continue;
        auto b = HoleCentreCramerRaoBound(bi.spec, static_cast<int>(k));
        crb[k] = b ? b->trace() : NAN;
        auto bg =
            HoleCentreCramerRaoBound(bi.spec, static_cast<int>(k), {.estimate_gain_slopes = true});
        crb_g[k] = bg ? bg->trace() : NAN;
      }
      // Interleaved timing: every method sees the same machine load; the best run counts.
      std::vector<std::vector<Found>> results(methods.size());
      std::vector<double> best(methods.size(), 1e300), best_cpu(methods.size(), 1e300);
      for (int rep = 0; rep < repeat; ++rep) {
        for (size_t m = 0; m < methods.size(); ++m) {
          const double c0 = CpuMs();
          const auto t0 = std::chrono::steady_clock::now();
          results[m] = methods[m].second(img, set.options);
          best[m] = std::min(best[m], Ms(std::chrono::steady_clock::now() - t0));
          best_cpu[m] = std::min(best_cpu[m], CpuMs() - c0);
        }
      }
      for (size_t m = 0; m < methods.size(); ++m) {
        const std::vector<Found>& found = results[m];
        Stats& s = st[m];
        s.total_ms += best[m];
        s.total_cpu_ms += best_cpu[m];
        s.worst_vs_hough = std::max(s.worst_vs_hough, best[m] / best[1]);
        ++s.frames;
        std::vector<bool> used(found.size(), false);
        for (size_t k = 0; k < bi.spec.holes.size(); ++k) {
          const RenderHole& h = bi.spec.holes[k];
          int jbest = -1;
          double dbest = 0.5 * std::min(h.a_px, h.b_px);
          for (size_t j = 0; j < found.size(); ++j) {
            const double dist = (found[j].c - h.centre_px).norm();
            if (!used[j] && dist < dbest) {
              dbest = dist;
              jbest = static_cast<int>(j);
            }
          }
          if (!bi.complete[k]) continue;  // a detection of a partial hole stays unmatched: false
          ++s.truth;
          if (jbest < 0) {
            ++s.misses;
            continue;
          }
          used[jbest] = true;
          ++s.matched;
          const Eigen::Vector2d e = found[jbest].c - h.centre_px;
          s.sum_e2 += e.squaredNorm();
          s.max_e = std::max(s.max_e, e.norm());
          s.sum_crb += crb[k];
          s.sum_crb_g += crb_g[k];
          const double sg = found[jbest].sigma;
          s.sum_s2 += sg * sg;
          s.sum_z2 += sg > 0 ? e.squaredNorm() / (2 * sg * sg) : 0;
        }
        s.false_det += static_cast<int>(std::count(used.begin(), used.end(), false));
      }
    }
    const double hough_ms = st[1].total_ms / std::max(1, st[1].frames);
    std::string drillcal_line;
    std::printf("set %s (%zu images: %s)\n", set.name.c_str(), set.images.size(),
                set.description.c_str());
    std::printf(
        "| %-18s | %5s | %5s | %5s | %9s | %9s | %9s | %9s | %11s | %6s | %8s | %6s | %7s |\n",
        "method", "holes", "miss", "false", "RMS px", "max px", "CRB px", "RMS/CRB", "sigma ratio",
        "z", "ms/frame", "speed", "cpu ms");
    std::printf(
        "|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(20, '-').c_str(),
        std::string(7, '-').c_str(), std::string(7, '-').c_str(), std::string(7, '-').c_str(),
        std::string(11, '-').c_str(), std::string(11, '-').c_str(), std::string(11, '-').c_str(),
        std::string(11, '-').c_str(), std::string(13, '-').c_str(), std::string(8, '-').c_str(),
        std::string(10, '-').c_str(), std::string(8, '-').c_str(), std::string(9, '-').c_str());
    for (size_t m = 0; m < methods.size(); ++m) {
      const Stats& s = st[m];
      const bool any = s.matched > 0;
      const double rms = any ? std::sqrt(s.sum_e2 / s.matched) : NAN;
      const double crb = any && set.crb_applies ? std::sqrt(s.sum_crb / s.matched) : NAN;
      const double crb_g = any && set.crb_applies ? std::sqrt(s.sum_crb_g / s.matched) : NAN;
      const double ratio = any && s.sum_s2 > 0 ? std::sqrt(s.sum_e2 / (2 * s.matched)) /
                                                     std::sqrt(s.sum_s2 / s.matched)
                                               : NAN;
      const double z = any && s.sum_s2 > 0 ? std::sqrt(s.sum_z2 / s.matched) : NAN;
      const double ms = s.total_ms / std::max(1, s.frames);
      std::printf(
          "| %-18s | %5d | %5d | %5d | %9s | %9s | %9s | %9s | %11s | %6s | %8s | %6s | %7s |\n",
          methods[m].first.c_str(), s.truth, s.misses, s.false_det, Cell(rms, "%.4f", any).c_str(),
          Cell(s.max_e, "%.4f", any).c_str(), Cell(crb, "%.4f", any).c_str(),
          Cell(rms / crb, "%.2f", any && set.crb_applies).c_str(),
          Cell(ratio, "%.2f", s.has_sigma && any).c_str(),
          Cell(z, "%.2f", s.has_sigma && any).c_str(), Cell(ms, "%.1f").c_str(),
          Cell(hough_ms / ms, "%.1fx").c_str(),
          Cell(s.total_cpu_ms / std::max(1, s.frames), "%.1f").c_str());
      if (m == 0) {
        const double target = set.name == "clean" ? 0.01 : 0.03;
        const bool calibrated = !any || (ratio >= 1 / 1.5 && ratio <= 1.5 && z <= 1.5);
        bool ok;
        if (set.issue14) {
          // Every complete hole, no false detection, sigma honest, within 1.2x the CRB where
          // the bound applies: the bound of a detector that estimates the local gain, as this
          // one must (CRB_g; the known-gain CRB of the table's columns is unattainable where
          // clipping leaves only the edge pixels to tell the gain from the centre: `crisp`).
          ok = s.misses == 0 && s.false_det == 0 && calibrated &&
               (!any || !set.crb_applies || rms / crb_g <= 1.2);
        } else {
          ok = s.misses == 0 && s.false_det == 0 && (!any || rms <= target) && ms < hough_ms &&
               calibrated;
        }
        if (!ok) failed.push_back(set.name);
        all_targets = all_targets && ok;
        worst_ratio = std::max(worst_ratio, s.worst_vs_hough);
        drillcal_line = Cell(ms / hough_ms, "%.2f") + ", worst frame " +
                        Cell(s.worst_vs_hough, "%.2f") + "; 4 digits: RMS/CRB " +
                        Cell(rms / crb, "%.4f", any && set.crb_applies) + ", sigma ratio " +
                        Cell(ratio, "%.4f", any) + ", z " + Cell(z, "%.4f", any) + ", sigma/CRB " +
                        Cell(std::sqrt(2 * s.sum_s2 / std::max(1, s.matched)) / crb, "%.4f",
                             any && set.crb_applies) +
                        "; gain estimated: CRB_g/CRB " +
                        Cell(crb_g / crb, "%.4f", any && set.crb_applies) + ", RMS/CRB_g " +
                        Cell(rms / crb_g, "%.4f", any && set.crb_applies);
      }
    }
    if (!set.crb_applies) std::printf("(no CRB: %s)\n", set.crb_note.c_str());
    std::printf("drillcal / HoughCircles time: %s\n\n", drillcal_line.c_str());
  }
  std::string failed_list;
  for (const std::string& f : failed) failed_list += " " + f;
  std::printf(
      "drillcal targets (RMS <= 0.01 px clean, <= 0.03 px others; no miss, no false detection; "
      "faster than\n"
      "HoughCircles; sigma ratio and z within 1.5; issue 14 sets: RMS <= 1.2 CRB_g where it "
      "applies,\n"
      "CRB_g = the bound with the local gain slopes estimated): %s%s\n",
      all_targets ? "all met" : "NOT met on", failed_list.c_str());
  std::printf("drillcal / HoughCircles time, worst frame of all sets: %.2f (target <= 0.5)\n",
              worst_ratio);
  return 0;
}
