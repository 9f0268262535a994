#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

namespace {
// Simulates a move of the robot by d_tool with the camera rotated by theta from its mount.
DirectionMove Simulate(const Eigen::Vector2d& d_tool, double theta_deg, double mount_deg, double s,
                       double noise_px, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const double a = DegToRad(mount_deg + theta_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  DirectionMove m;
  m.move_in_tool_mm = d_tool;
  const Eigen::Vector2d dv = -(r.transpose() * d_tool);
  int k = 0;
  for (const Eigen::Vector2d base :
       {Eigen::Vector2d(947, 700), Eigen::Vector2d(470, 686), Eigen::Vector2d(959, 224)}) {
    const std::string id = "P" + std::to_string(++k);
    m.before[id] = base + noise_px * Eigen::Vector2d(g(rng), g(rng));
    m.after[id] = base + s * dv + noise_px * Eigen::Vector2d(g(rng), g(rng));
  }
  return m;
}
}  // namespace

TEST_CASE("Direction calibration recovers the camera rotation exactly from noise-free moves") {
  std::mt19937_64 rng(5);
  DirectionCalibrationOptions o;
  o.px_per_mm = 47.741;
  for (double theta : {-2.0, -0.3, 0.0, 0.66, 5.0}) {
    const std::vector<DirectionMove> moves = {Simulate({4.493, 0}, theta, 90, o.px_per_mm, 0, rng),
                                              Simulate({0, 11.5}, theta, 90, o.px_per_mm, 0, rng)};
    auto s = CalibrateDirection(moves, o);
    REQUIRE(s.ok());
    CHECK(s->camera_rotation_deg == Approx(theta).margin(1e-10));
    CHECK(s->scale_ratio == Approx(1.0).margin(1e-12));
    CHECK(s->rms_mm < 1e-10);
  }
}

TEST_CASE("Direction calibration: the paper's sign convention (move along -Y tool)") {
  // Paper 2.2: moving L along tool -Y puts the hole at (x0 + L cos(theta), y0 - L sin(theta)).
  const double theta = DegToRad(3.0), L = 10.0, s = 50.0;
  DirectionMove m;
  m.move_in_tool_mm = {0, -L};
  m.before["P"] = {800, 600};
  m.after["P"] =
      Eigen::Vector2d(800, 600) + s * Eigen::Vector2d(L * std::cos(theta), -L * std::sin(theta));
  DirectionCalibrationOptions o;
  o.px_per_mm = s;
  auto r = CalibrateDirection({m}, o);
  REQUIRE(r.ok());
  CHECK(r->camera_rotation_deg == Approx(3.0).margin(1e-10));
}

TEST_CASE(
    "Direction calibration: stated sigma matches the scatter, scale error shows in scale_ratio") {
  std::mt19937_64 rng(6);
  DirectionCalibrationOptions o;
  o.px_per_mm = 50.0;
  double ss = 0, sig = 0;
  const int trials = 3000;
  for (int i = 0; i < trials; ++i) {
    auto s = CalibrateDirection(
        {Simulate({5, 0}, 0.4, 90, 50.0, 0.1, rng), Simulate({0, 10}, 0.4, 90, 50.0, 0.1, rng)}, o);
    REQUIRE(s.ok());
    ss += (s->camera_rotation_deg - 0.4) * (s->camera_rotation_deg - 0.4);
    sig += s->sigma_rotation_deg;
  }
  INFO("rms " << std::sqrt(ss / trials) << " stated " << sig / trials);
  CHECK(sig / trials / std::sqrt(ss / trials) == Approx(1.0).epsilon(0.2));
  auto scaled = CalibrateDirection({Simulate({5, 0}, 0.0, 90, 51.0, 0.0, rng)}, o);
  REQUIRE(scaled.ok());
  CHECK(scaled->scale_ratio == Approx(51.0 / 50.0).epsilon(1e-12));
}

TEST_CASE("Direction calibration: bad input") {
  DirectionCalibrationOptions o;
  CHECK_FALSE(CalibrateDirection({}, o).ok());  // no scale
  o.px_per_mm = 50;
  CHECK(CalibrateDirection({}, o).error().message.find("at least one") != std::string::npos);
  DirectionMove tiny;
  tiny.move_in_tool_mm = {0.01, 0};
  tiny.before["P1"] = {0, 0};
  tiny.after["P1"] = {0, 0};
  CHECK(CalibrateDirection({tiny}, o).error().message.find("shorter") != std::string::npos);
  DirectionMove nohole;
  nohole.move_in_tool_mm = {5, 0};
  nohole.before["P1"] = {0, 0};
  nohole.after["P2"] = {0, 0};
  CHECK(CalibrateDirection({nohole}, o).error().code == ErrorCode::kNotFound);
}

TEST_CASE("MoveInTool expresses a base move in the tool frame of the first pose") {
  const XyzAbc before{100, 200, 300, 90, 0, 0};  // tool X = base Y
  const XyzAbc after{100, 205, 300, 90, 0, 0};
  const Eigen::Vector3d d = MoveInTool(before, after);
  CHECK((d - Eigen::Vector3d(5, 0, 0)).norm() < 1e-12);
}

namespace {
Eigen::Matrix2d R2(double deg) {
  const double a = DegToRad(deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}
}  // namespace

TEST_CASE("Direction calibration uses the head's turn over a move, not only its translation") {
  // Forward geometry written here: holes fixed on the plate at head coordinates q (before the
  // move) = [R(mount + theta) (v - s), h]; after the head pose changes by (R, t) =
  // head_before_from_head_after they are at R^T (q - t); the camera sees v = R(mount + theta)^T
  // q_xy + s. The paper's position 1 turns A by 0.01 deg.
  const double theta = 0.3, mount = 90, px = 20, h = 45;
  const Eigen::Vector2d centre(800, 600), s(-150, 150);
  DirectionCalibrationOptions o;
  o.px_per_mm = px;
  o.camera_mount_deg = mount;
  o.image_centre_px = centre;
  o.spindle_in_visual_mm = s;
  o.surface_depth_mm = h;
  std::vector<DirectionMove> moves;
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector3d>> poses = {
      {{5, 0}, {0.002, -0.001, 0.01}}, {{0, 5}, {-0.001, 0.002, -0.008}}, {{-4, 3}, {0, 0, 0.012}}};
  for (const auto& [t2, turn_deg] : poses) {
    DirectionMove m;
    m.move_in_tool_mm = t2;
    m.turn_in_head_deg = turn_deg;
    const Eigen::Vector3d w = turn_deg * DegToRad(1.0);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    const Eigen::Vector3d t(t2.x(), t2.y(), 0);
    int k = 0;
    for (const Eigen::Vector2d v : {Eigen::Vector2d(-6, -4), Eigen::Vector2d(5, -5),
                                    Eigen::Vector2d(4, 6), Eigen::Vector2d(-3, 5)}) {
      const Eigen::Vector2d qxy = R2(mount + theta) * (v - s);
      const Eigen::Vector3d q(qxy.x(), qxy.y(), h);
      const Eigen::Vector3d q_after = r.transpose() * (q - t);
      const Eigen::Vector2d v_after = R2(mount + theta).transpose() * q_after.head<2>() + s;
      const std::string id = "P" + std::to_string(++k);
      m.before[id] = centre + px * v;
      m.after[id] = centre + px * v_after;
    }
    moves.push_back(m);
  }
  auto with_turn = CalibrateDirection(moves, o);
  REQUIRE(with_turn.ok());
  CHECK(with_turn->camera_rotation_deg == Approx(theta).margin(1e-6));
  CHECK(with_turn->rms_mm < 1e-6);
  // The same images read as pure translations: the 0.01 deg turns, 212 mm from the spindle axis,
  // move the holes by ~0.04 mm across 5 mm moves and bias theta by hundredths of a degree (a
  // camera-rotation error that moves a hole 215 mm from the spindle by ~0.08 mm).
  for (auto& m : moves) m.turn_in_head_deg.setZero();
  auto translation_only = CalibrateDirection(moves, o);
  REQUIRE(translation_only.ok());
  CHECK(std::abs(translation_only->camera_rotation_deg - theta) > 0.01);
  CHECK(translation_only->rms_mm > 0.01);
  // A move that is not a translation at all is refused with the reason.
  moves[0].turn_in_head_deg = {0, 0, 2.0};
  auto turned = CalibrateDirection(moves, o);
  REQUIRE_FALSE(turned.ok());
  CHECK(turned.error().message.find("turned") != std::string::npos);
}

TEST_CASE("Direction calibration: holes of one move share its robot error in the stated sigma") {
  // Each move's robot error (0.01 mm per axis) displaces all its holes alike; detection adds
  // 0.001 mm per hole. An independent-holes sigma would be ~sqrt(5) too small.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  const double px = 25, theta = -0.2, sigma_move = 0.01, sigma_hole = 0.001;
  DirectionCalibrationOptions o;
  o.px_per_mm = px;
  const std::vector<Eigen::Vector2d> dirs = {{5, 0},  {0, 5},     {-5, 0},
                                             {0, -5}, {3.5, 3.5}, {-3.5, 3.5}};
  double ss = 0, stated = 0, move_est = 0;
  const int trials = 1500;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<DirectionMove> moves;
    for (const Eigen::Vector2d& d : dirs) {
      DirectionMove m;
      m.move_in_tool_mm = d;
      const Eigen::Vector2d dv = -(R2(90 + theta).transpose() * d);
      const Eigen::Vector2d shared = sigma_move * Eigen::Vector2d(g(rng), g(rng));
      for (int k = 0; k < 5; ++k) {
        const Eigen::Vector2d base(300 + 100 * k, 400 + 37 * k);
        const std::string id = "P" + std::to_string(k);
        m.before[id] = base;
        m.after[id] = base + px * (dv + shared + sigma_hole * Eigen::Vector2d(g(rng), g(rng)));
      }
      moves.push_back(m);
    }
    auto s = CalibrateDirection(moves, o);
    REQUIRE(s.ok());
    ss += (s->camera_rotation_deg - theta) * (s->camera_rotation_deg - theta);
    stated += s->sigma_rotation_deg;
    move_est += s->sigma_move_mm;
  }
  const double rms = std::sqrt(ss / trials);
  INFO("rms " << rms << " stated " << stated / trials << " move sigma " << move_est / trials);
  CHECK(stated / trials / rms == Approx(1.0).epsilon(0.25));
  CHECK(move_est / trials == Approx(sigma_move).epsilon(0.25));
  // The declared robot is a floor: a robot declared 5x worse per move raises the stated sigma.
  o.robot_sigma_mm = 5 * sigma_move / std::sqrt(2.0);
  std::vector<DirectionMove> one;
  for (const Eigen::Vector2d& d : dirs) {
    DirectionMove m;
    m.move_in_tool_mm = d;
    m.before["P"] = {500, 500};
    m.after["P"] = Eigen::Vector2d(500, 500) - px * (R2(90 + theta).transpose() * d);
    one.push_back(m);
  }
  auto floored = CalibrateDirection(one, o);
  REQUIRE(floored.ok());
  CHECK(floored->sigma_move_mm == Approx(5 * sigma_move).epsilon(1e-9));
}

namespace {
// One trial of the workflow's direction step made physically, without the calibration's own
// formulas: plate holes near the camera axis and the spindle hole under the TCP, fixed in the
// world; the head at each pose off its commanded place by a fresh position error (sigma_p per
// axis) and a fresh turn about the TCP (sigma_o per axis), shared by every hole of that image; a
// hole's image is its place in the actual head (orthographic along head Z) seen through the
// camera's rotation. Four 5 mm plate moves and the long sighting move whose "before" is where the
// spindle hole was seen at another pose (the position calibration).
struct PhysicalDirectionCell {
  double px = 50, mount = 90, theta = 0.35, depth = 45, sigma_p = 0, sigma_o_deg = 0;
  Eigen::Vector2d centre{800, 600}, spindle_visual{106.2, -186.6};

  struct Pose {
    Eigen::Matrix3d turn;
    Eigen::Vector3d at;
  };
  Pose Reach(const Eigen::Vector2d& commanded, std::mt19937_64& rng) const {
    std::normal_distribution<double> g(0, 1);
    const Eigen::Vector3d w = DegToRad(sigma_o_deg) * Eigen::Vector3d(g(rng), g(rng), g(rng));
    Pose p;
    p.turn = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                          : Eigen::Matrix3d::Identity();
    p.at = Eigen::Vector3d(commanded.x(), commanded.y(), 0) +
           sigma_p * Eigen::Vector3d(g(rng), g(rng), g(rng));
    return p;
  }
  Eigen::Vector2d Pixel(const Eigen::Vector3d& world, const Pose& head) const {
    const Eigen::Vector3d q = head.turn.transpose() * (world - head.at);  // in the actual head
    return centre + px * (R2(mount + theta).transpose() * q.head<2>() + spindle_visual);
  }
  std::vector<DirectionMove> Trial(std::mt19937_64& rng) const {
    const Eigen::Vector2d axis = -(R2(mount + theta) * spindle_visual);  // camera axis, head XY
    std::vector<Eigen::Vector3d> plate;
    for (const Eigen::Vector2d off :
         {Eigen::Vector2d(-4, -3), Eigen::Vector2d(5, 1), Eigen::Vector2d(0.5, 6)})
      plate.emplace_back(axis.x() + off.x(), axis.y() + off.y(), depth);
    std::vector<DirectionMove> moves;
    for (const Eigen::Vector2d d : {Eigen::Vector2d(5, 0), Eigen::Vector2d(0, 5),
                                    Eigen::Vector2d(-5, 0), Eigen::Vector2d(0, -5)}) {
      DirectionMove m;
      m.move_in_tool_mm = d;
      const Pose before = Reach(Eigen::Vector2d::Zero(), rng), after = Reach(d, rng);
      for (size_t k = 0; k < plate.size(); ++k) {
        const std::string id = "P" + std::to_string(k + 1);
        m.before[id] = Pixel(plate[k], before);
        m.after[id] = Pixel(plate[k], after);
      }
      moves.push_back(m);
    }
    DirectionMove sight;
    const Eigen::Vector3d spindle_hole(0, 0, depth);
    sight.move_in_tool_mm = -axis;
    sight.before["S"] = Pixel(spindle_hole, Reach(Eigen::Vector2d::Zero(), rng));
    sight.after["S"] = Pixel(spindle_hole, Reach(-axis, rng));
    moves.push_back(sight);
    return moves;
  }
};
}  // namespace

TEST_CASE(
    "Direction calibration: the robot's turn is taken at each hole's place, so the stated "
    "sigma matches a physically simulated cell") {
  // The robot of the ideal virtual cell (RP 0.02 mm: 0.0055 mm per axis; 0.002 deg per axis) and
  // its turn alone: the stated sigma of the camera rotation against the rms of its actual error
  // over 3000 trials. A bound with the whole lever (hypot(215, 45) mm) for every direction
  // states 1.2x (both) to 1.4x (turn alone) the actual scatter.
  for (const auto& [sp, so] :
       {std::pair{0.02 / 3.616, 0.002}, std::pair{0.0, 0.002}, std::pair{0.02 / 3.616, 0.0}}) {
    PhysicalDirectionCell cell;
    cell.sigma_p = sp;
    cell.sigma_o_deg = so;
    DirectionCalibrationOptions o;
    o.px_per_mm = cell.px;
    o.camera_mount_deg = cell.mount;
    o.image_centre_px = cell.centre;
    o.spindle_in_visual_mm = cell.spindle_visual;
    o.surface_depth_mm = cell.depth;
    o.robot_sigma_mm = sp;
    o.robot_orientation_sigma_deg = so;
    std::mt19937_64 rng(77);
    const int trials = 3000;
    double ss = 0, stated = 0;
    for (int k = 0; k < trials; ++k) {
      auto s = CalibrateDirection(cell.Trial(rng), o);
      REQUIRE(s.ok());
      ss += std::pow(s->camera_rotation_deg - cell.theta, 2);
      stated += s->sigma_rotation_deg;
    }
    const double rms = std::sqrt(ss / trials), mean_stated = stated / trials;
    INFO("sigma_p " << sp << " sigma_o " << so << ": rms " << rms << " deg, stated " << mean_stated
                    << " deg");
    CHECK(mean_stated / rms == Approx(1.0).epsilon(0.1));
  }
}
