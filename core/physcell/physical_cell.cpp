#include "core/physcell/physical_cell.h"

#include "core/geometry/rotation.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace drillcal::physcell {

namespace {

Status Bad(const std::string& m) {
  return MakeError(ErrorCode::kInvalidArgument, "physical cell: " + m);
}

bool Finite(const XyzAbc& p) {
  for (double v : p.ToArray()) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Two unit vectors perpendicular to n and to each other.
std::pair<Eigen::Vector3d, Eigen::Vector3d> PlaneBasis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = n.cross(a).normalized();
  return {e1, n.cross(e1).normalized()};
}

}  // namespace

Status PhysicalCellConfig::Validate() const {
  const PinholeCamera& c = head.camera;
  if (c.width < 64 || c.height < 64 || c.width > 10000 || c.height > 10000)
    return Bad("image size must be 64..10000 px");
  for (double v :
       {c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, c.k3, c.p1, c.p2, c.tau_x_deg, c.tau_y_deg}) {
    if (!std::isfinite(v)) return Bad("a camera parameter is not finite");
  }
  if (!(c.fx > 100 && c.fy > 100)) return Bad("the focal length must exceed 100 px");
  if (std::abs(c.tau_x_deg) > 10 || std::abs(c.tau_y_deg) > 10)
    return Bad("the sensor tilt must be within +/-10 deg");
  if (!head.camera_centre_mm.allFinite() || !head.laser_emitter_mm.allFinite() ||
      !head.tool_from_camera.allFinite() || !head.laser_beam.allFinite())
    return Bad("a head position is not finite");
  if (std::abs(head.laser_beam.norm() - 1) > 1e-9)
    return Bad("the laser beam must be a unit vector");
  if ((head.tool_from_camera.transpose() * head.tool_from_camera - Eigen::Matrix3d::Identity())
              .norm() > 1e-9 ||
      head.tool_from_camera.determinant() < 0)
    return Bad("tool_from_camera must be a rotation");
  if (!(head.laser_reference_mm > 10 && head.laser_range_mm > 1 && head.laser_scale > 0.5 &&
        head.laser_scale < 2 && head.laser_noise_mm >= 0))
    return Bad("laser reference, range, scale or noise out of range");
  if (!(robot.repeatability_mm >= 0 && robot.orientation_deg >= 0 && robot.abs_position_mm >= 0 &&
        robot.abs_orientation_deg >= 0 && robot.abs_wavelength_mm > 100))
    return Bad("robot errors must be >= 0 and the field's wavelength above 100 mm");
  if (!Finite(plate.base_from_plate) || !Finite(part.nominal_base) ||
      !Finite(part.installation_error))
    return Bad("a pose is not finite");
  if (plate.holes.size() < 2) return Bad("the plate needs at least two holes");
  if (part.datum_holes.size() < 3) return Bad("the part needs at least three datum holes");
  for (const auto& h : part.datum_holes) {
    if (!h.nominal_mm.allFinite() || std::abs(h.normal.norm() - 1) > 1e-6)
      return Bad("datum hole '" + h.id + "' needs a finite position and a unit normal");
  }
  if (!(plate.tolerance_mm >= 0 && part.tolerance_mm >= 0 && teach_sigma_mm >= 0 &&
        std::isfinite(part.delta_t_k) && std::abs(part.delta_t_k) < 100 &&
        std::isfinite(part.alpha_per_k) && std::abs(part.alpha_per_k) < 1e-3))
    return Bad("tolerances, temperature or expansion coefficient out of range");
  const PartBending& bend = part.bending;
  if (!(std::isfinite(bend.sag_mm) && std::abs(bend.sag_mm) <= 50 && bend.length_mm >= 100 &&
        bend.length_mm <= 50000 && std::isfinite(bend.direction_deg) &&
        std::isfinite(bend.centre_x_mm)))
    return Bad(
        "the part's bending: |sag_mm| <= 50, length_mm 100..50000, finite direction "
        "and centre");
  if (!(imaging.noise_grey >= 0 && imaging.blur_sigma_px >= 0 && imaging.gradient >= 0 &&
        imaging.gradient < 0.9))
    return Bad("imaging noise, blur or gradient out of range");
  return Ok{};
}

PhysicalCell::PhysicalCell(PhysicalCellConfig config)
    : config_(std::move(config)), rng_(config_.seed) {
  // What was made: drawn once per cell from its own stream (independent of the moves).
  std::mt19937_64 made(config_.seed * 0x9E3779B97F4A7C15ULL + 17);
  std::normal_distribution<double> g(0.0, 1.0);
  const double sp = 0.5 * config_.plate.tolerance_mm;
  for (const auto& h : config_.plate.holes) {
    PlateHoleTruth t = h;
    t.nominal_mm += sp * Eigen::Vector2d(g(made), g(made));
    plate_as_made_.push_back(t);
  }
  plate_as_made_.push_back({"S",
                            config_.plate.spindle_hole_mm + sp * Eigen::Vector2d(g(made), g(made)),
                            config_.plate.spindle_hole_diameter_mm});
  const double scale = 1 + config_.part.alpha_per_k * config_.part.delta_t_k;
  const double sd = 0.5 * config_.part.tolerance_mm;
  for (const auto& h : config_.part.datum_holes) {
    const Eigen::Vector3d warm = scale * h.nominal_mm;
    datum_as_made_.push_back(Bent(warm) + sd * Eigen::Vector3d(g(made), g(made), g(made)));
    datum_normal_.push_back(BentTurn(warm) * h.normal);
  }

  // The absolute-accuracy field: per component three plane waves, each at most a third of the
  // component's bound A / sqrt(3), so |dp| <= A everywhere.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto waves = [&](double amplitude, std::vector<Wave>* out) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d dir(g(made), g(made), g(made));
        dir.normalize();
        const double lambda = config_.robot.abs_wavelength_mm * (0.7 + 0.7 * u(made));
        out[axis].push_back(
            {dir * (2 * kPi / lambda), 2 * kPi * u(made), amplitude / (3 * std::sqrt(3.0))});
      }
    }
  };
  waves(config_.robot.abs_position_mm, abs_pos_);
  waves(DegToRad(config_.robot.abs_orientation_deg), abs_rot_);

  // The teach: the cutter into the spindle hole as made (within the operator's teach error), the
  // tool axis along the plate normal, turned so that the plate shows at plate_rotation_in_view;
  // the operator jogs until the *physical* TCP is there, so the reported pose absorbs the robot's
  // absolute error at the plate. Then the controller lifts it along the tool axis.
  const Rigid3 plate = RigidFromXyzAbc(config_.plate.base_from_plate);
  const Eigen::Vector2d s =
      plate_as_made_.back().nominal_mm + config_.teach_sigma_mm * Eigen::Vector2d(g(made), g(made));
  const Eigen::Vector3d hole = plate * Eigen::Vector3d(s.x(), s.y(), 0.0);
  const Eigen::Matrix3d want =
      plate.linear() *
      Eigen::AngleAxisd(-DegToRad(config_.plate_rotation_in_view_deg + config_.camera_mount_deg),
                        Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  Eigen::Vector3d p = hole;
  Eigen::Matrix3d r = want;
  for (int it = 0; it < 20; ++it) {
    p = hole - AbsPositionError(p);
    r = RotationFromRotationVector(-AbsRotationError(p)) * want;
  }
  taught_plate_pose_ = XyzAbcFromRigid(MakeRigid(r, p - config_.teach_lift_mm * r.col(2)));
  reported_ = taught_plate_pose_;
  reported_.z += 200.0;  // start above the plate, clear of everything
  physical_ = PhysicalFromCommanded(reported_);
}

// The arc: radius R = L^2 / (8 s) (a chord L with sagitta s), centre of curvature R along the
// bending direction d from the chord's middle. A point at arc length u = x - x0 along the surface
// and at w = p.d off it lands at angle u / R on the arc of radius R - w; the component across
// (along x cross d) is kept.
Eigen::Vector3d PhysicalCell::Bent(const Eigen::Vector3d& p) const {
  const PartBending& b = config_.part.bending;
  if (b.sag_mm == 0.0) return p;
  const double r = b.length_mm * b.length_mm / (8.0 * b.sag_mm);
  const double phi = DegToRad(b.direction_deg);
  const Eigen::Vector3d d(0.0, std::sin(phi), std::cos(phi));
  const Eigen::Vector3d e = Eigen::Vector3d::UnitX().cross(d);
  const double u = p.x() - b.centre_x_mm, w = p.dot(d), across = p.dot(e);
  const double t = u / r;
  return (b.centre_x_mm + (r - w) * std::sin(t)) * Eigen::Vector3d::UnitX() +
         (r - (r - w) * std::cos(t)) * d + across * e;
}

Eigen::Matrix3d PhysicalCell::BentTurn(const Eigen::Vector3d& p) const {
  const PartBending& b = config_.part.bending;
  if (b.sag_mm == 0.0) return Eigen::Matrix3d::Identity();
  const double r = b.length_mm * b.length_mm / (8.0 * b.sag_mm);
  const double phi = DegToRad(b.direction_deg);
  const Eigen::Vector3d d(0.0, std::sin(phi), std::cos(phi));
  const Eigen::Vector3d e = Eigen::Vector3d::UnitX().cross(d);
  const double t = (p.x() - b.centre_x_mm) / r;
  // x turns into the arc's tangent, d into the arc's inward normal, e stays.
  Eigen::Matrix3d from, to;
  from << Eigen::Vector3d::UnitX(), d, e;
  to << std::cos(t) * Eigen::Vector3d::UnitX() + std::sin(t) * d,
      -std::sin(t) * Eigen::Vector3d::UnitX() + std::cos(t) * d, e;
  return to * from.transpose();
}

double PhysicalCell::Field(const std::vector<Wave>& w, const Eigen::Vector3d& p) {
  double v = 0;
  for (const Wave& x : w) v += x.amplitude * std::sin(x.k.dot(p) + x.phase);
  return v;
}

Eigen::Vector3d PhysicalCell::AbsPositionError(const Eigen::Vector3d& p) const {
  return {Field(abs_pos_[0], p), Field(abs_pos_[1], p), Field(abs_pos_[2], p)};
}

Eigen::Vector3d PhysicalCell::AbsRotationError(const Eigen::Vector3d& p) const {
  return {Field(abs_rot_[0], p), Field(abs_rot_[1], p), Field(abs_rot_[2], p)};
}

Rigid3 PhysicalCell::PhysicalFromCommanded(const XyzAbc& commanded) const {
  const Rigid3 c = RigidFromXyzAbc(commanded);
  const Eigen::Vector3d p = c.translation();
  return MakeRigid(RotationFromRotationVector(AbsRotationError(p)) * c.linear(),
                   p + AbsPositionError(p));
}

XyzAbc PhysicalCell::ReportedPose() const {
  std::lock_guard<std::mutex> lock(mu_);
  return reported_;
}

Rigid3 PhysicalCell::PhysicalPose() const {
  std::lock_guard<std::mutex> lock(mu_);
  return physical_;
}

Status PhysicalCell::MoveTo(const XyzAbc& target) {
  if (!Finite(target))
    return MakeError(ErrorCode::kInvalidArgument, "robot: the target pose has a non-finite value");
  if (Eigen::Vector3d(target.x, target.y, target.z).norm() > 4000.0)
    return MakeError(ErrorCode::kRefused,
                     "robot: the target is out of reach (more than 4 m from the base)");
  const Rigid3 nominal = PhysicalFromCommanded(target);
  std::lock_guard<std::mutex> lock(mu_);
  std::normal_distribution<double> g(0.0, 1.0);
  const double sp = config_.robot.repeatability_mm / 3.616,
               so = DegToRad(config_.robot.orientation_deg);
  const Eigen::Vector3d dp(sp * g(rng_), sp * g(rng_), sp * g(rng_));
  const Eigen::Vector3d dr(so * g(rng_), so * g(rng_), so * g(rng_));
  physical_ =
      MakeRigid(RotationFromRotationVector(dr) * nominal.linear(), nominal.translation() + dp);
  reported_ = target;
  return Ok{};
}

void PhysicalCell::PlaceGauge(std::optional<double> height_mm) {
  std::lock_guard<std::mutex> lock(mu_);
  gauge_mm_ = height_mm;
}

Rigid3 PhysicalCell::ActualPartFromWorkpiece() const {
  return RigidFromXyzAbc(config_.part.nominal_base) *
         RigidFromXyzAbc(config_.part.installation_error);
}

std::vector<Eigen::Vector3d> PhysicalCell::TrueDatumHolesInBase() const {
  const Rigid3 a = ActualPartFromWorkpiece();
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : datum_as_made_) out.push_back(a * p);
  return out;
}

std::vector<Eigen::Vector3d> PhysicalCell::TrueProgramHolesInBase() const {
  const Rigid3 a = ActualPartFromWorkpiece();
  const double scale = 1 + config_.part.alpha_per_k * config_.part.delta_t_k;
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : config_.part.program_holes) out.push_back(a * Bent(scale * p));
  return out;
}

Eigen::Vector3d PhysicalCell::DrillPoint(const Eigen::Vector3d& commanded_tcp) const {
  return commanded_tcp + AbsPositionError(commanded_tcp);
}

std::vector<PhysicalCell::Circle> PhysicalCell::Circles() const {
  std::vector<Circle> out;
  const Rigid3 plate = RigidFromXyzAbc(config_.plate.base_from_plate);
  const Eigen::Vector3d plate_n = plate.linear().col(2);
  for (const auto& h : plate_as_made_)
    out.push_back({plate * Eigen::Vector3d(h.nominal_mm.x(), h.nominal_mm.y(), 0.0), plate_n,
                   0.5 * h.diameter_mm});
  const Rigid3 part = ActualPartFromWorkpiece();
  for (size_t i = 0; i < datum_as_made_.size(); ++i) {
    out.push_back({part * datum_as_made_[i], part.linear() * datum_normal_[i],
                   0.5 * config_.part.datum_hole_diameter_mm});
  }
  return out;
}

Result<cv::Mat> PhysicalCell::GrabImage() {
  Rigid3 physical;
  uint64_t frame;
  {
    std::lock_guard<std::mutex> lock(mu_);
    physical = physical_;
    frame = ++frames_;
  }
  const PhysicalHead& head = config_.head;
  const PinholeCamera& cam = head.camera;
  const PhysicalImaging& im = config_.imaging;
  const Rigid3 camera_from_base =
      (physical * MakeRigid(head.tool_from_camera, head.camera_centre_mm)).inverse();

  // Illumination: a linear fall-off along one direction and a radial vignetting.
  cv::Mat light(cam.height, cam.width, CV_32F);
  const double ga = DegToRad(im.gradient_direction_deg);
  const Eigen::Vector2d gd(std::cos(ga), std::sin(ga));
  const double span = std::abs(gd.x()) * cam.width + std::abs(gd.y()) * cam.height;
  const Eigen::Vector2d mid(0.5 * (cam.width - 1), 0.5 * (cam.height - 1));
  const double half_diag = mid.norm();
  for (int v = 0; v < cam.height; ++v) {
    float* row = light.ptr<float>(v);
    for (int uu = 0; uu < cam.width; ++uu) {
      const Eigen::Vector2d q = Eigen::Vector2d(uu, v) - mid;
      const double t = gd.dot(q) / span;  // -0.5 .. 0.5
      const double rho = q.norm() / half_diag;
      row[uu] = static_cast<float>(im.background_grey * (1 - im.gradient * (t + 0.5)) *
                                   (1 - im.vignetting * rho * rho));
    }
  }
  // Hole coverage per pixel: the pixel's ray meets the hole's plane at a point whose distance to
  // the rim, in pixels, gives an anti-aliased edge (a one-pixel ramp).
  cv::Mat cover = cv::Mat::zeros(cam.height, cam.width, CV_32F);
  for (const Circle& c : Circles()) {
    const Eigen::Vector3d cc = camera_from_base * c.centre;
    const Eigen::Vector3d n = camera_from_base.linear() * c.normal;
    if (cc.z() <= 1.0 || std::abs(n.z()) < 0.2) continue;  // behind the lens or edge-on
    const auto [e1, e2] = PlaneBasis(n);
    double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
    bool ok = true;
    for (int k = 0; k < 32 && ok; ++k) {
      const double phi = 2 * kPi * k / 32;
      const auto px = cam.Project(cc + c.radius_mm * (std::cos(phi) * e1 + std::sin(phi) * e2));
      if (!px) {
        ok = false;
        break;
      }
      u0 = std::min(u0, px->x());
      u1 = std::max(u1, px->x());
      v0 = std::min(v0, px->y());
      v1 = std::max(v1, px->y());
    }
    if (!ok) continue;
    const int iu0 = std::max(0, static_cast<int>(std::floor(u0)) - 3),
              iu1 = std::min(cam.width - 1, static_cast<int>(std::ceil(u1)) + 3),
              iv0 = std::max(0, static_cast<int>(std::floor(v0)) - 3),
              iv1 = std::min(cam.height - 1, static_cast<int>(std::ceil(v1)) + 3);
    for (int v = iv0; v <= iv1; ++v) {
      float* row = cover.ptr<float>(v);
      for (int uu = iu0; uu <= iu1; ++uu) {
        const Eigen::Vector3d d = cam.Ray(Eigen::Vector2d(uu, v));
        const double denom = n.dot(d);
        if (std::abs(denom) < 1e-9) continue;
        const double t = n.dot(cc) / denom;
        if (t <= 0) continue;
        const Eigen::Vector3d q = t * d;
        const double mm_per_px = q.z() / cam.fx;
        const double dist_px = ((q - cc).norm() - c.radius_mm) / mm_per_px;
        const float f = static_cast<float>(std::clamp(0.5 - dist_px, 0.0, 1.0));
        row[uu] = std::max(row[uu], f);
      }
    }
  }
  cv::Mat img = light.mul(1.0f - cover) + cover * static_cast<float>(im.hole_grey);
  if (im.blur_sigma_px > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), im.blur_sigma_px);
  if (im.noise_grey > 0) {
    cv::Mat noise(img.size(), CV_32F);
    cv::RNG rng(config_.seed * 1000003ULL + frame);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, im.noise_grey);
    img += noise;
  }
  cv::Mat out;
  img.convertTo(out, CV_8U);  // rounds and clips to 0..255
  return out;
}

Result<double> PhysicalCell::ReadLaserMm() {
  Rigid3 physical;
  std::optional<double> gauge;
  double noise = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    physical = physical_;
    gauge = gauge_mm_;
    noise = std::normal_distribution<double>(0.0, 1.0)(rng_) * config_.head.laser_noise_mm;
  }
  const PhysicalHead& head = config_.head;
  const Eigen::Vector3d origin = physical * head.laser_emitter_mm;
  const Eigen::Vector3d dir = physical.linear() * head.laser_beam;
  double best = std::numeric_limits<double>::infinity();
  auto hit = [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& n, const Eigen::Vector3d& centre,
                 double radius) {
    const double denom = n.dot(dir);
    if (std::abs(denom) < 1e-6) return;
    const double t = n.dot(p0 - origin) / denom;
    if (t <= 0 || (origin + t * dir - centre).norm() > radius) return;
    best = std::min(best, t);
  };
  // The plate (or the gauge block's top face on it) ...
  const Rigid3 plate = RigidFromXyzAbc(config_.plate.base_from_plate);
  Eigen::Vector2d lo = config_.plate.spindle_hole_mm, hi = lo;
  for (const auto& h : config_.plate.holes) {
    lo = lo.cwiseMin(h.nominal_mm);
    hi = hi.cwiseMax(h.nominal_mm);
  }
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  hit(plate * Eigen::Vector3d(0, 0, gauge ? -*gauge : 0.0), plate.linear().col(2),
      plate * Eigen::Vector3d(mid.x(), mid.y(), 0),
      0.5 * (hi - lo).norm() + config_.plate.extent_mm);
  // ... and the part's surface at the datum hole nearest to where the beam would read 0.
  const Rigid3 part = ActualPartFromWorkpiece();
  const Eigen::Vector3d aim = origin + head.laser_reference_mm * dir;
  double nearest = std::numeric_limits<double>::infinity();
  int k_near = -1;
  for (size_t i = 0; i < datum_as_made_.size(); ++i) {
    const double d = (part * datum_as_made_[i] - aim).norm();
    if (d < nearest) {
      nearest = d;
      k_near = static_cast<int>(i);
    }
  }
  if (k_near >= 0) {
    const Eigen::Vector3d c = part * datum_as_made_[k_near];
    hit(c, part.linear() * datum_normal_[k_near], c, 200.0);
  }
  if (!std::isfinite(best))
    return MakeError(ErrorCode::kDevice,
                     "laser: no surface under the beam; check that the spot falls on the part");
  const double reading = head.laser_scale * best - head.laser_reference_mm;
  if (std::abs(reading) > head.laser_range_mm)
    return MakeError(ErrorCode::kDevice,
                     "laser: the surface is out of the measuring range; move closer to the part");
  return reading + noise;
}

}  // namespace drillcal::physcell
