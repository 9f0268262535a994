// Steps 1-3b of the procedure: position, direction and laser calibration, laser zero.
#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/measurement_kinds.h"
#include "core/workflow/live_guidance.h"
#include "core/workflow/procedure.h"
#include "core/workflow/procedure_util.h"
#include "core/workflow/step_acceptance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace drillcal::workflow {
namespace detail {

Result<Capture> CaptureHere(CellIo& io, const HoleDetectorOptions& detector) {
  Capture c;
  auto pose = io.ReadPose();
  if (!pose) return pose.error();
  c.base_from_tool = *pose;
  auto img = io.GrabImage();
  if (!img) return img.error();
  c.image = *img;
  auto det = DetectHoles(c.image, detector);
  if (!det)
    return FromDevice(
        MakeError(det.error().code, DRILLCAL_TEXT("hole detection: ") + det.error().message),
        det.error().source);
  c.detection = *det;
  return c;
}

Result<double> ReadLaserAveraged(CellIo& io, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    auto r = io.ReadLaserMm();
    if (!r) return r.error();
    sum += *r;
  }
  return sum / n;
}

double LaserZeroTiltSigmaMm(const CellConfig& cfg, double lever_mm) {
  return RobotSigmaAtLeverMm(0.0, DeclaredRobot(cfg).orientation_sigma_deg, lever_mm);
}

double LaserZeroSigmaMm(const CellConfig& cfg, const LaserZeroSummary& zero, double beam_angle_deg,
                        double lever_mm) {
  // s_z0 is read at one pose: the robot's error along the approach axis shifts it by sp / sin,
  // its turn there by the lever to the spot times the angle (issue 15: 30 repeated head checks
  // scattered 0.0099 mm where the position term alone claimed 0.0059 mm).
  const double sp = DeclaredRobot(cfg).PositionSigmaMm();
  const double st = std::sin(DegToRad(beam_angle_deg > 0 ? beam_angle_deg : 90.0));
  return std::hypot(std::hypot(zero.sigma_mean_mm, sp / st), LaserZeroTiltSigmaMm(cfg, lever_mm));
}

Status Move(CellIo& io, const XyzAbc& target, const std::string& why) {
  auto s = io.MoveTo(target, why);
  if (!s)
    return FromDevice(MakeError(s.error().code, why + ": " + s.error().message), s.error().source);
  return Ok{};
}

std::vector<XyzAbc> ClearancePath(const XyzAbc& from, const XyzAbc& to, const CellConfig& cfg,
                                  const std::vector<XyzAbc>& via, double local_mm) {
  const Rigid3 f = RigidFromXyzAbc(from), t = RigidFromXyzAbc(to);
  const Eigen::Vector3d d = t.translation() - f.translation();
  const Eigen::Vector3d axis = f.linear() * ToolFromHeadRotation(cfg.approach_axis).col(2);
  const double turn = RotationAngleDeg(t.linear() * f.linear().transpose());
  const bool near = d.norm() < local_mm && turn < 1.0;
  const bool along_axis = turn < 1.0 && (d - d.dot(axis) * axis).norm() < 0.5;
  if (via.empty() && (near || along_axis)) return {to};
  // Up by (at least) the difference between clearance and safety height, along each end's own
  // tool axis ("up" is head -Z: away from the surface). The lower end goes up further, so both
  // lifted points sit at one height along the mean up direction and the move across is level:
  // it neither climbs nor dips between places of different heights.
  const double lift_mm = cfg.clearance_height_mm - cfg.safety_height_mm;
  const Eigen::Matrix3d head = ToolFromHeadRotation(cfg.approach_axis);
  const Eigen::Vector3d up_from = (f.linear() * head * Eigen::Vector3d(0, 0, -1)).normalized();
  const Eigen::Vector3d up_to = (t.linear() * head * Eigen::Vector3d(0, 0, -1)).normalized();
  Eigen::Vector3d up = up_from + up_to;
  up = up.norm() > 1e-6 ? up.normalized() : up_from;
  double lift_from = lift_mm, lift_to = lift_mm;
  const double h_from = up.dot(f.translation() + lift_from * up_from);
  const double h_to = up.dot(t.translation() + lift_to * up_to);
  // up.dot(up_end) >= cos(90 deg / 2) for ends up to 90 deg apart; 0.1 bounds the extra lift.
  if (h_from < h_to)
    lift_from += (h_to - h_from) / std::max(up.dot(up_from), 0.1);
  else
    lift_to += (h_from - h_to) / std::max(up.dot(up_to), 0.1);
  std::vector<XyzAbc> path;
  path.push_back(OffsetInHead(from, Eigen::Vector3d(0, 0, -lift_from), cfg.approach_axis));
  for (const XyzAbc& v : via) path.push_back(v);
  path.push_back(OffsetInHead(to, Eigen::Vector3d(0, 0, -lift_to), cfg.approach_axis));
  path.push_back(to);
  return path;
}

Status MoveViaClearance(CellIo& io, const CellConfig& cfg, const XyzAbc& to, const std::string& why,
                        const std::vector<XyzAbc>& via) {
  auto from = io.ReadPose();
  if (!from) return from.error();
  const std::vector<XyzAbc> path = ClearancePath(*from, to, cfg, via);
  for (std::size_t i = 0; i < path.size(); ++i) {
    std::string leg = why;
    if (path.size() > 1) {
      if (i == 0)
        leg += Format(DRILLCAL_TEXT(": up to the clearance height (%.0f mm above the higher end)"),
                      cfg.clearance_height_mm);
      else if (i + 2 < path.size())
        leg += Format(DRILLCAL_TEXT(": via pose %zu of %zu"), i, via.size());
      else if (i + 2 == path.size())
        leg += ": across at the clearance height";
      else
        leg += ": down to the measuring height";
    }
    if (auto s = Move(io, path[i], leg); !s) return s;
  }
  return Ok{};
}

}  // namespace detail

XyzAbc OffsetInHead(const XyzAbc& pose, const Eigen::Vector3d& d_head, ToolApproachAxis axis) {
  const Rigid3 t = RigidFromXyzAbc(pose);
  const Eigen::Vector3d d_base = t.linear() * ToolFromHeadRotation(axis) * d_head;
  XyzAbc out = pose;
  out.x += d_base.x();
  out.y += d_base.y();
  out.z += d_base.z();
  return out;
}

std::string TaughtPlatePoseWhy(const std::string& what, const CellConfig& cfg) {
  return what + Format(DRILLCAL_TEXT(": to the taught plate pose (spindle axis over the plate's "
                                     "spindle centre hole, pressure foot at the %.0f mm safety "
                                     "height above the plate)"),
                       cfg.safety_height_mm);
}

namespace {

PlateIdentificationOptions IdOptions(const CellConfig& cfg) {
  PlateIdentificationOptions o;
  o.expected_rotation_deg = cfg.plate_rotation_in_view_deg;
  o.rotation_tolerance_deg = cfg.plate_rotation_tolerance_deg;
  return o;
}

// Detects and identifies the plate holes at the current pose.
Result<std::pair<Capture, PlateIdentification>> CapturePlate(CellIo& io, const CellConfig& cfg) {
  auto cap = detail::CaptureHere(io, cfg.detector);
  if (!cap) return cap.error();
  auto id = IdentifyPlateHoles(cap->detection.holes, cfg.plate, IdOptions(cfg));
  if (!id) {
    return FromDevice(
        MakeError(id.error().code,
                  Format(DRILLCAL_TEXT("the calibration plate was not recognised (%zu "
                                       "holes detected): "),
                         cap->detection.holes.size()) +
                      id.error().message),
        id.error().source);
  }
  return std::make_pair(std::move(*cap), std::move(*id));
}

}  // namespace

namespace {
// The laser calibration's way up from `here`: when `here` is a measuring pose over the plate (the
// taught plate pose's orientation and height along the tool axis, more than a local move away)
// and the gauge height (laser_calibration_lift_mm above the safety height) is at or above the
// clearance height, the pose straight above `here` at the gauge height, from where the move
// across to the gauge pose is level and clear. Otherwise nullopt (go through the clearance
// height).
std::optional<XyzAbc> LiftOverPlate(const XyzAbc& here, const CellConfig& cfg) {
  if (cfg.laser_calibration_lift_mm < cfg.clearance_height_mm - cfg.safety_height_mm)
    return std::nullopt;
  const Rigid3 h = RigidFromXyzAbc(here), p = RigidFromXyzAbc(cfg.plate_calibration_pose);
  if (RotationAngleDeg(h.linear() * p.linear().transpose()) >= 1.0) return std::nullopt;
  const Eigen::Vector3d axis = p.linear() * ToolFromHeadRotation(cfg.approach_axis).col(2);
  const Eigen::Vector3d d = h.translation() - p.translation();
  if (std::abs(d.dot(axis)) > 1.0) return std::nullopt;  // not at the plate's measuring height
  if ((d - d.dot(axis) * axis).norm() < 30.0) return std::nullopt;  // a local move: straight
  return OffsetInHead(here, Eigen::Vector3d(0, 0, -cfg.laser_calibration_lift_mm),
                      cfg.approach_axis);
}

// The spindle offset's standard uncertainty per axis in the budget: the plate image fixes the
// spindle in the view, so a robot position error at that pose moves the plate in the image by as
// much (per axis) and a tilt by the safety height times the angle, on top of the fit's own sigma
// (radial, so / sqrt(2) per axis).
double SpindleSigmaPerAxisMm(const CellConfig& cfg, const PositionCalibrationSummary& pos) {
  const RobotUncertainty robot = detail::DeclaredRobot(cfg);
  const double sp = robot.PositionSigmaMm(),
               tilt = cfg.safety_height_mm * DegToRad(robot.orientation_sigma_deg);
  return std::sqrt(0.5 * pos.sigma_spindle_mm * pos.sigma_spindle_mm + sp * sp + tilt * tilt);
}
}  // namespace

Result<PositionStepResult> RunPositionCalibration(CellIo& io, const CellConfig& cfg,
                                                  MeasurementSink& sink) {
  if (auto s = cfg.Validate(); !s) return s.error();
  // From wherever the robot is (the part, after an earlier session) to the plate: through the
  // clearance height and the cell's via poses in reverse order.
  const std::vector<XyzAbc> back_via(cfg.via_poses.rbegin(), cfg.via_poses.rend());
  if (auto s = detail::MoveViaClearance(
          io, cfg, cfg.plate_calibration_pose,
          TaughtPlatePoseWhy(DRILLCAL_TEXT("position calibration"), cfg), back_via);
      !s) {
    return s.error();
  }
  auto cp = CapturePlate(io, cfg);
  if (!cp) return cp.error();
  PositionStepResult r;
  r.capture = std::move(cp->first);
  r.identification = std::move(cp->second);
  session::PlateCapture rec{r.capture.base_from_tool, r.identification.holes, cfg.plate};
  if (auto s = sink.Record(session::Step::kPositionCalibration, session::kinds::kPlateImage,
                           codec::ToJson(rec), r.capture.image);
      !s) {
    return s.error();
  }
  PlateScaleOptions so;
  so.plate = cfg.plate;
  auto scale = CalibratePlateScale(r.identification.holes, so);
  if (!scale) return scale.error();
  r.scale = *scale;
  PositionCalibrationOptions po;
  po.plate = cfg.plate;
  po.image_centre_px = cfg.ImageCentre();
  po.px_per_mm = r.scale.px_per_mm;
  auto pos = CalibratePosition(r.identification.holes, po);
  if (!pos) return pos.error();
  r.position = *pos;
  r.acceptance = AcceptPosition(r.identification, r.scale, r.position, cfg.plate.holes.size());
  // What the budget carries for the spindle offset is more than the image fit's sigma: the robot's
  // error at this one pose enters it in full. Said here, so the number the technician reads with
  // the step is the one the frame's prediction uses.
  r.acceptance.reasons.push_back(Format(
      DRILLCAL_TEXT(
          "in the uncertainty budget the spindle offset is uncertain by %.4f mm per axis (the "
          "image fit with the robot's repeatability and tilt at the plate pose)"),
      SpindleSigmaPerAxisMm(cfg, r.position)));
  return r;
}

namespace {
DirectionCalibrationOptions DirectionOptionsFor(const CellConfig& cfg,
                                                const PositionStepResult& pos) {
  DirectionCalibrationOptions o;
  o.px_per_mm = pos.scale.px_per_mm;
  o.camera_mount_deg = cfg.camera_mount_deg;
  o.image_centre_px = cfg.ImageCentre();
  o.spindle_in_visual_mm = pos.position.spindle_in_visual_mm;
  o.surface_depth_mm = cfg.safety_height_mm;
  // The robot's declared scatter per pose: its position sigma and its turn about the TCP (taken
  // at each hole's place by the calibration).
  o.robot_sigma_mm = RobotSigmaAtLeverMm(cfg.RobotRepeatabilityMm(), 0, 0);
  o.robot_orientation_sigma_deg = cfg.robot_orientation_deg;
  return o;
}
}  // namespace

Result<DirectionStepResult> RunDirectionCalibration(CellIo& io, const CellConfig& cfg,
                                                    const PositionStepResult& pos,
                                                    MeasurementSink& sink) {
  if (auto s = cfg.Validate(); !s) return s.error();
  DirectionStepResult r;
  const XyzAbc p0 = cfg.plate_calibration_pose;
  int index = 0;
  double rotation_so_far = 0;  // theta from the moves measured so far (the live view's guess)
  // What the live view expects: the spindle from step 1 and the hole of `holes` nearest the image
  // centre.
  auto PlateGuidance = [&cfg](const PositionStepResult& p, const PixelHoles& holes,
                              const std::string& when) {
    LiveGuidance g;
    g.spindle_px =
        PixelFromVisual(p.position.spindle_in_visual_mm, cfg.ImageCentre(), p.scale.px_per_mm);
    std::string id;
    Eigen::Vector2d px;
    if (NearestHole(holes, cfg.ImageCentre(), &id, &px)) {
      g.target_px = px;
      g.target_label = id + " " + when;
      double diameter = cfg.plate.hole_diameter_mm;
      for (const auto& h : cfg.plate.holes)
        if (h.id == id && h.diameter_mm > 0) diameter = h.diameter_mm;
      g.target_radius_px = 0.5 * diameter * p.scale.px_per_mm;
    }
    return g;
  };
  auto record = [&](const Capture& c, const PixelHoles& holes, bool after) -> Status {
    session::DirectionCapture rec{index, after, c.base_from_tool, holes};
    auto s = sink.Record(session::Step::kDirectionCalibration, session::kinds::kDirectionImage,
                         codec::ToJson(rec), c.image);
    if (!s) return s.error();
    return Ok{};
  };
  for (const Eigen::Vector2d& m : cfg.direction_moves_mm) {
    const std::string back =
        index == 0 ? TaughtPlatePoseWhy(DRILLCAL_TEXT("direction calibration, start pose"), cfg)
                   : Format(DRILLCAL_TEXT("direction calibration: back to the start "
                                          "pose after move %d, before move %d"),
                            index, index + 1);
    if (auto s = detail::Move(io, p0, back); !s) return s.error();
    // The plate where step 1 saw it (the same taught pose).
    io.ShowGuidance(PlateGuidance(pos, pos.identification.holes, "expected"));
    auto before = CapturePlate(io, cfg);
    if (!before) return before.error();
    if (auto s = record(before->first, before->second.holes, false); !s) return s.error();
    const XyzAbc target = OffsetInHead(p0, Eigen::Vector3d(m.x(), m.y(), 0), cfg.approach_axis);
    if (auto s = detail::Move(
            io, target,
            Format(
                DRILLCAL_TEXT(
                    "direction calibration, move %d: %.1f mm along head X, %.1f mm along head Y"),
                index + 1, m.x(), m.y()));
        !s) {
      return s.error();
    }
    // The plate shifted by the move, with the nominal camera mount and the rotation measured so
    // far (none before the first move).
    {
      PixelHoles shifted;
      for (const auto& [id, px] : before->second.holes)
        shifted[id] =
            PixelAfterHeadMove(px, m, pos.scale.px_per_mm, cfg.camera_mount_deg, rotation_so_far);
      io.ShowGuidance(
          PlateGuidance(pos, shifted, Format(DRILLCAL_TEXT("after move %d"), index + 1)));
    }
    auto after = CapturePlate(io, cfg);
    if (!after) return after.error();
    if (auto s = record(after->first, after->second.holes, true); !s) return s.error();
    DirectionMove dm;
    dm.move_in_tool_mm =
        MoveInHead(before->first.base_from_tool, after->first.base_from_tool, cfg.approach_axis)
            .head<2>();
    dm.turn_in_head_deg =
        TurnInHeadDeg(before->first.base_from_tool, after->first.base_from_tool, cfg.approach_axis);
    dm.before = before->second.holes;
    dm.after = after->second.holes;
    r.moves.push_back(dm);
    ++index;
    if (auto so_far = CalibrateDirection(r.moves, DirectionOptionsFor(cfg, pos)))
      rotation_so_far = so_far->camera_rotation_deg;
  }
  const DirectionCalibrationOptions o = DirectionOptionsFor(cfg, pos);
  // The gates' lever: the holes' distance from the TCP (the spindle offset and the safety height).
  const double lever = std::hypot(pos.position.spindle_in_visual_mm.norm(), cfg.safety_height_mm);
  auto plate_only = CalibrateDirection(r.moves, o);
  if (!plate_only) return plate_only.error();
  r.plate_only = *plate_only;

  if (cfg.spindle_hole_sighting) {
    // Put the camera axis over the spindle centre hole: move by Rz(mount) * d in the head plane.
    // The sighting is measured from the start pose p0, the taught plate pose where step 1 saw the
    // spindle position, so the robot goes to the sighting pose straight from the end of the last
    // plate move, through the clearance height: a move back to p0 first would take no image and
    // only cost a stop.
    const XyzAbc start_pose = p0;
    const double a = DegToRad(cfg.camera_mount_deg + plate_only->camera_rotation_deg);
    Eigen::Matrix2d rm;
    rm << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Eigen::Vector2d d = pos.position.spindle_in_visual_mm;
    const Eigen::Vector2d shift = rm * d;
    const XyzAbc sight =
        OffsetInHead(p0, Eigen::Vector3d(shift.x(), shift.y(), 0), cfg.approach_axis);
    if (auto s = detail::MoveViaClearance(
            io, cfg, sight,
            Format(
                DRILLCAL_TEXT(
                    "direction calibration, sighting: camera over the spindle hole (%.1f mm move)"),
                shift.norm()));
        !s) {
      return s.error();
    }
    HoleDetectorOptions det = cfg.detector;
    const double r_px = 0.5 * cfg.spindle_hole_diameter_mm * pos.scale.px_per_mm;
    det.min_radius_px = 0.7 * r_px;
    det.max_radius_px = 1.3 * r_px;
    {
      LiveGuidance g;
      g.spindle_px = PixelFromVisual(d, cfg.ImageCentre(), pos.scale.px_per_mm);
      g.target_px = cfg.ImageCentre();  // the sighting puts the camera axis over the hole
      g.target_radius_px = r_px;
      g.target_label = DRILLCAL_TEXT("spindle hole expected");
      io.ShowGuidance(g);
    }
    auto cap = detail::CaptureHere(io, det);
    if (!cap) return cap.error();
    const Eigen::Vector2d centre = cfg.ImageCentre();
    const DetectedHole* best = nullptr;
    for (const auto& h : cap->detection.holes) {
      if (!best || (h.centre_px - centre).norm() < (best->centre_px - centre).norm()) best = &h;
    }
    if (!best) {
      return MakeError(
          ErrorCode::kNotFound,
          DRILLCAL_TEXT("direction calibration: the spindle centre hole is not in the image after "
                        "the sighting move; check the spindle-hole diameter in the cell "
                        "configuration and the position calibration"));
    }
    DirectionMove dm;
    dm.move_in_tool_mm = MoveInHead(start_pose, cap->base_from_tool, cfg.approach_axis).head<2>();
    dm.turn_in_head_deg = TurnInHeadDeg(start_pose, cap->base_from_tool, cfg.approach_axis);
    dm.before["S"] = PixelFromVisual(d, centre, pos.scale.px_per_mm);
    dm.after["S"] = best->centre_px;
    if (auto s = record(*cap, dm.after, true); !s) return s.error();
    r.moves.push_back(dm);
    r.sighting_used = true;
  }
  auto all = CalibrateDirection(r.moves, o);
  if (!all) return all.error();
  r.summary = *all;
  r.acceptance =
      AcceptDirection(r.summary, r.sighting_used,
                      GatesFor(cfg.robot_repeatability_mm, cfg.robot_orientation_deg, lever,
                               static_cast<int>(r.moves.size()), cfg.laser_samples));
  if (r.sighting_used) {
    r.acceptance.reasons.push_back(
        Format(DRILLCAL_TEXT("the paper's short moves alone give %.4f +/- %.4f deg"),
               r.plate_only.camera_rotation_deg, r.plate_only.sigma_rotation_deg));
  }
  return r;
}

Result<LaserStepResult> RunLaserCalibration(CellIo& io, const CellConfig& cfg,
                                            MeasurementSink& sink) {
  if (auto s = cfg.Validate(); !s) return s.error();
  const XyzAbc lifted =
      OffsetInHead(cfg.plate_calibration_pose,
                   Eigen::Vector3d(0, 0, -cfg.laser_calibration_lift_mm), cfg.approach_axis);
  const std::string why = Format(
      DRILLCAL_TEXT("laser calibration: %.0f mm above the safety height, room for the gauges"),
      cfg.laser_calibration_lift_mm);
  auto here = io.ReadPose();
  if (!here) return here.error();
  if (const std::optional<XyzAbc> up = LiftOverPlate(*here, cfg)) {
    // From a measuring pose over the plate (the spindle-hole sighting): straight up to the gauge
    // height, which is above the clearance height, then across at it: no climb to the clearance
    // height above the gauge pose and down again.
    if (auto s = detail::Move(io, *up, why + DRILLCAL_TEXT(": up to the gauge height")); !s)
      return s.error();
    if (auto s = detail::Move(io, lifted, why + DRILLCAL_TEXT(": across at the gauge height")); !s)
      return s.error();
  } else if (auto s = detail::MoveViaClearance(io, cfg, lifted, why); !s) {
    return s.error();
  }
  LaserStepResult r;
  for (double g : cfg.gauge_heights_mm) {
    OperatorRequest req;
    req.kind = OperatorRequest::Kind::kPlaceGauge;
    req.gauge_height_mm = g;
    req.instruction =
        g == 0
            ? std::string(DRILLCAL_TEXT(
                  "Remove every gauge block: the laser spot must fall on the bare plate."))
            : Format(
                  DRILLCAL_TEXT("Place the %.0f mm gauge block on the plate under the laser spot."),
                  g);
    if (auto s = io.AskOperator(req); !s) return s.error();
    auto v = detail::ReadLaserAveraged(io, cfg.laser_samples);
    if (!v)
      return FromDevice(
          MakeError(v.error().code, Format(DRILLCAL_TEXT("laser calibration, gauge %.0f mm: "), g) +
                                        v.error().message),
          v.error().source);
    // A gauge that is not under the spot (or the previous one left in place) reads as the last
    // one did: a block of another height must change the reading by about that height (by
    // 1/sin of the beam angle; half of it is a safe bound). Asked again twice, then refused.
    for (int again = 0; !r.heights_mm.empty(); ++again) {
      const double dh = std::abs(g - r.heights_mm.back());
      const double dr = std::abs(*v - r.readings_mm.back());
      if (dh == 0 || dr >= 0.5 * dh) break;
      const std::string why = Format(
          DRILLCAL_TEXT(
              "the laser reads %.3f mm, %.3f mm from its reading with the %.0f mm gauge; a %.0f mm "
              "difference in height must change it by about %.0f mm"),
          *v, dr, r.heights_mm.back(), dh, dh);
      if (again == 2)
        return MakeError(ErrorCode::kInvalidArgument,
                         Format(DRILLCAL_TEXT("laser calibration, gauge %.0f mm: "), g) + why +
                             DRILLCAL_TEXT(". Check that the gauge block lies flat under the "
                                           "laser spot and repeat the step."));
      OperatorRequest retry = req;
      retry.instruction =
          DRILLCAL_TEXT("The gauge block does not seem to be under the laser spot: ") + why + ". " +
          req.instruction;
      if (auto s = io.AskOperator(retry); !s) return s.error();
      v = detail::ReadLaserAveraged(io, cfg.laser_samples);
      if (!v)
        return FromDevice(MakeError(v.error().code,
                                    Format(DRILLCAL_TEXT("laser calibration, gauge %.0f mm: "), g) +
                                        v.error().message),
                          v.error().source);
    }
    r.heights_mm.push_back(g);
    r.readings_mm.push_back(*v);
    session::LaserGaugeReading rec{g, *v};
    if (auto s = sink.Record(session::Step::kLaserCalibration, session::kinds::kLaserGauge,
                             codec::ToJson(rec), cv::Mat());
        !s)
      return s.error();
  }
  OperatorRequest done;
  done.kind = OperatorRequest::Kind::kRemoveGauge;
  done.instruction = DRILLCAL_TEXT("Remove the gauge block from the plate.");
  if (auto s = io.AskOperator(done); !s) return s.error();
  auto lc = CalibrateLaser(r.heights_mm, r.readings_mm);
  if (!lc) return lc.error();
  r.summary = *lc;
  r.acceptance = AcceptLaser(r.summary);
  return r;
}

Result<LaserZeroStepResult> RunLaserZero(CellIo& io, const CellConfig& cfg, MeasurementSink& sink) {
  if (auto s = cfg.Validate(); !s) return s.error();
  if (auto s = detail::Move(io, cfg.plate_calibration_pose,
                            TaughtPlatePoseWhy(DRILLCAL_TEXT("laser zero"), cfg));
      !s) {
    return s.error();
  }
  LaserZeroStepResult r;
  for (int i = 0; i < cfg.zero_samples; ++i) {
    auto v = io.ReadLaserMm();
    if (!v)
      return FromDevice(
          MakeError(v.error().code, DRILLCAL_TEXT("laser zero: ") + v.error().message),
          v.error().source);
    r.readings_mm.push_back(*v);
    session::LaserZeroReading rec{*v, cfg.safety_height_mm};
    if (auto s = sink.Record(session::Step::kLaserZeroing, session::kinds::kLaserZero,
                             codec::ToJson(rec), cv::Mat());
        !s)
      return s.error();
  }
  auto z = ZeroLaser(r.readings_mm, cfg.safety_height_mm);
  if (!z) return z.error();
  r.summary = *z;
  r.acceptance = AcceptLaserZero(
      r.summary, GatesFor(cfg.robot_repeatability_mm, cfg.robot_orientation_deg, 0,
                          static_cast<int>(cfg.direction_moves_mm.size()), cfg.laser_samples));
  return r;
}

HeadCalibration AssembleHeadCalibration(const CellConfig& cfg, const PositionStepResult& pos,
                                        const DirectionStepResult& dir,
                                        const LaserStepResult& laser,
                                        const LaserZeroStepResult& zero) {
  HeadCalibration c;
  c.approach_axis = cfg.approach_axis;
  c.px_per_mm = pos.scale.px_per_mm;
  c.image_centre_px = cfg.ImageCentre();
  c.spindle_in_visual_mm = pos.position.spindle_in_visual_mm;
  c.camera_mount_deg = cfg.camera_mount_deg;
  c.camera_rotation_deg = dir.summary.camera_rotation_deg;
  c.laser_beam_angle_deg = laser.summary.beam_angle_deg;
  c.laser_reading_sign = laser.summary.reading_sign;
  c.laser_zero_mm = zero.summary.s_z0_mm;
  c.safety_height_mm = cfg.safety_height_mm;
  c.camera_standoff_mm = cfg.camera_standoff_mm;
  c.uncertainty = AssembleHeadUncertainty(cfg, pos, dir, laser, zero);
  return c;
}

HeadUncertainty AssembleHeadUncertainty(const CellConfig& cfg, const PositionStepResult& pos,
                                        const DirectionStepResult& dir,
                                        const LaserStepResult& laser,
                                        const LaserZeroStepResult& zero) {
  // The robot's own scatter enters every calibration value measured from a robot pose; the
  // steps' sigmas come from their image or reading residuals only (docs/UNCERTAINTY.md).
  const RobotUncertainty robot = detail::DeclaredRobot(cfg);
  const double sp = robot.PositionSigmaMm();
  HeadUncertainty u;
  u.px_per_mm = pos.scale.sigma_px_per_mm;
  // With a perspective lens the scale is read at whatever depth the robot put the plate: its
  // position error along the approach axis and its turn over the lever to the view move the plate
  // by delta and the scale by px_per_mm * delta / standoff (issue 15: on the kr500 cell, 250 mm
  // standoff, the measured scale's error was 16x the plate fit's sigma, 0.0058 px/mm rms).
  if (cfg.camera_standoff_mm > 0) {
    const double depth_mm =
        RobotSigmaAtLeverMm(cfg.RobotRepeatabilityMm(), robot.orientation_sigma_deg,
                            pos.position.spindle_in_visual_mm.norm());
    u.px_per_mm = std::hypot(u.px_per_mm, pos.scale.px_per_mm * depth_mm / cfg.camera_standoff_mm);
  }
  u.spindle_mm = SpindleSigmaPerAxisMm(cfg, pos.position);
  // The direction step's sigma already holds the declared robot per move (its position error at
  // the move's two poses and its turn at each hole's place). Only when it has none (a single hole
  // displacement): each move's displacement carries two poses' scatter (sqrt(2) sp per axis), so
  // the angle of a fit over moves of length L_i is uncertain by sqrt(2) sp / sqrt(sum L_i^2).
  // (Before 2026-12-22 the robot's turn was added here as well, as a bound over the whole lever:
  // 1.2-1.4x the camera rotation's actual scatter in the Monte-Carlo runs.)
  if (dir.summary.sigma_rotation_deg > 0) {
    u.camera_rotation_deg = dir.summary.sigma_rotation_deg;
  } else {
    double l2 = 0;
    for (const auto& m : dir.moves) l2 += m.move_in_tool_mm.squaredNorm();
    const double robot_theta = l2 > 0 ? RadToDeg(std::sqrt(2.0) * sp / std::sqrt(l2)) : 0.0;
    u.camera_rotation_deg = std::hypot(robot_theta, robot.orientation_sigma_deg);
  }
  u.laser_beam_angle_deg = laser.summary.sigma_beam_angle_deg;
  const double lever_mm = pos.position.spindle_in_visual_mm.norm();
  u.laser_zero_mm =
      detail::LaserZeroSigmaMm(cfg, zero.summary, laser.summary.beam_angle_deg, lever_mm);
  u.laser_zero_tilt_mm = detail::LaserZeroTiltSigmaMm(cfg, lever_mm);
  u.laser_reading_mm = zero.summary.sigma_mm;
  return u;
}

}  // namespace drillcal::workflow
