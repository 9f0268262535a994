#pragma once

#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/session/session_types.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace drillcal::workflow {

struct DatumMeasurement;  // core/workflow/procedure.h

// Something the operator has to do by hand (the virtual cell does it itself).
struct OperatorRequest {
  enum class Kind { kPlaceGauge, kRemoveGauge, kConfirm } kind = Kind::kConfirm;
  double gauge_height_mm = 0;  // kPlaceGauge
  std::string instruction;     // one or two sentences for the technician
};

// What the live image should show besides the holes detected in it, in image pixels (OpenCV
// convention), predicted by the procedure from the calibration it measures with: where the spindle
// axis meets the surface (the spindle position of step 1) and where the procedure expects its next
// target to appear (a datum hole while searching for or centring on it, a plate hole after a
// direction move, the spindle hole before the sighting). Drawn over the frames grabbed after it.
struct LiveGuidance {
  std::optional<Eigen::Vector2d> spindle_px;
  std::optional<Eigen::Vector2d> target_px;
  double target_radius_px = 0;  // the expected hole's radius (0: a mark only)
  std::string target_label;     // "P2 expected"
};

// Seconds of the steady (monotonic) wall clock since this process first asked.
inline double WallClockS() {
  static const std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
}

// The devices of a cell as the procedure sees them: blocking calls that return when the device has
// answered (or failed, with a sentence a technician can act on). Implementations: the virtual cell
// in-process, the protocol clients, the GUI (which asks the operator before every motion).
class CellIo {
 public:
  virtual ~CellIo() = default;
  // The robot's current TCP pose base_from_tool ($POS_ACT), mm/deg.
  virtual Result<XyzAbc> ReadPose() = 0;
  // Moves the robot to `target` (base_from_tool) and returns when it has arrived; `why` says what
  // the move is for (shown to the operator with the target before the motion starts).
  virtual Status MoveTo(const XyzAbc& target, const std::string& why) = 0;
  // One camera frame (CV_8UC1).
  virtual Result<cv::Mat> GrabImage() = 0;
  // One laser distance, mm; out of range and sensor errors are Errors.
  virtual Result<double> ReadLaserMm() = 0;
  // Asks the operator to do something and waits until it is done (or refused).
  virtual Status AskOperator(const OperatorRequest& request) = 0;
  // What the live view draws over the frames grabbed from now on (until the next call); an
  // empty LiveGuidance clears it. Default: no live view, nothing to do.
  virtual void ShowGuidance(const LiveGuidance& guidance) { (void)guidance; }
  // The cell's clock, seconds (only differences mean anything): a real cell's measured wall time
  // (steady clock, the default); the virtual cell's modelled time of its moves, images and laser
  // readings (CellClockKind() "modelled").
  virtual double CellTimeS() { return WallClockS(); }
  virtual const char* CellClockKind() const { return "wall"; }
};

// Receives every raw measurement the moment it is taken (a session writer commits it at once).
class MeasurementSink {
 public:
  virtual ~MeasurementSink() = default;
  // `image` may be empty. Returns the stored id (or 0 when not stored).
  virtual Result<std::int64_t> Record(session::Step step, const std::string& kind,
                                      const nlohmann::json& payload, const cv::Mat& image) = 0;
  // Step 4's progress, typed: datum hole `done` of `planned` is measured (its records went to
  // Record before). Default: nothing.
  virtual void DatumHoleMeasured(const DatumMeasurement& hole, int done, int planned) {
    (void)hole;
    (void)done;
    (void)planned;
  }
  // The clock every measurement is stamped with (CellIo::CellTimeS) and its kind ("wall",
  // "modelled"). Default: the sink keeps no time.
  virtual void UseClock(std::function<double()> now_s, std::string kind) {
    (void)now_s;
    (void)kind;
  }
};

// Lets `sink` stamp its measurements with `io`'s clock (io must outlive the sink's use of it).
inline void UseCellClock(MeasurementSink& sink, CellIo& io) {
  sink.UseClock([&io] { return io.CellTimeS(); }, io.CellClockKind());
}

// A sink that keeps nothing.
class NullSink : public MeasurementSink {
 public:
  Result<std::int64_t> Record(session::Step, const std::string&, const nlohmann::json&,
                              const cv::Mat&) override {
    return std::int64_t{0};
  }
};

}  // namespace drillcal::workflow
