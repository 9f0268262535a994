#pragma once

// What the workflow worker shows of a running step, and nothing else: adapters between the
// workflow's interfaces (CellIo, MeasurementSink) and the GUI (the controller's signals, the live
// view's FrameSink), the question a step asks the operator in the GUI thread, and the status-strip
// texts of the devices. No workflow logic (that is core/workflow) and no device logic (that is
// devices/cell/CellDevices).
#include "core/workflow/cell_io.h"
#include "core/workflow/open_session.h"
#include "devices/cell/cell_devices.h"
#include "ui/device_status_bar.h"
#include "ui/frame_source.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/workflow_types.h"

#include <QMetaObject>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

namespace drillcal::ui {

// Where a running step's display goes (all owned by the worker).
struct StepDisplay {
  WorkflowController* controller = nullptr;
  FrameSink* frames = nullptr;  // may be null (no live view)
  std::uint64_t* frame_sequence = nullptr;
  const std::atomic<bool>* stopping = nullptr;
  const std::atomic<bool>* cancel = nullptr;
  // Pushes `image` (and its hole overlays) to the live view with the next sequence number; the
  // view keeps `image`, so a caller that goes on using its pixels passes a clone.
  void ShowImage(cv::Mat image, std::vector<HoleOverlay> holes = {}, double timestamp_s = -1,
                 std::vector<GuideMark> guides = {}) const;
};

// A step that stopped on the operator's cancel or on the application closing: the robot made no
// further motion.
Error Cancelled(const std::string& what);

// Runs `ask` in the GUI thread (through `controller`'s event queue) and blocks the worker until it
// answered; nullopt when the controller shuts down or the step is cancelled meanwhile.
template <typename T>
std::optional<T> AskGui(const StepDisplay& d, std::function<T()> ask) {
  struct State {
    std::mutex mutex;
    std::condition_variable cv;
    std::optional<T> answer;
  };
  auto state = std::make_shared<State>();
  QMetaObject::invokeMethod(
      d.controller,
      [state, ask] {
        T value = ask();
        std::lock_guard<std::mutex> lock(state->mutex);
        state->answer = std::move(value);
        state->cv.notify_all();
      },
      Qt::QueuedConnection);
  std::unique_lock<std::mutex> lock(state->mutex);
  while (!state->answer) {
    if (d.stopping->load() || d.cancel->load()) return std::nullopt;
    state->cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return state->answer;
}

// CellIo of one step: forwards to the devices' CellIo, shows every grabbed frame and laser reading,
// reports progress and stops at the next device call once the step is cancelled.
class StepIo : public workflow::CellIo {
 public:
  StepIo(StepDisplay display, workflow::CellIo& inner) : d_(display), inner_(inner) {}
  session::Step step = session::Step::kPositionCalibration;

  Result<XyzAbc> ReadPose() override;
  Status MoveTo(const XyzAbc& target, const std::string& why) override;
  Result<cv::Mat> GrabImage() override;
  Result<double> ReadLaserMm() override;
  Status AskOperator(const workflow::OperatorRequest& request) override;
  // Drawn over every frame this step grabs from now on (the spindle, the expected target).
  void ShowGuidance(const workflow::LiveGuidance& guidance) override;
  // A new step starts without the last one's marks.
  void ClearGuidance() { guides_.clear(); }
  // The devices' clock (the virtual cell's modelled time, a real cell's wall time).
  double CellTimeS() override { return inner_.CellTimeS(); }
  const char* CellClockKind() const override { return inner_.CellClockKind(); }

 private:
  Status Check() const;
  std::vector<GuideMark> guides_;
  StepDisplay d_;
  workflow::CellIo& inner_;
};

// Passes every raw measurement on to the session and shows each measured datum hole: its image
// with the hole's centre and the laser reading (the per-hole progress of step 4).
class ProgressSink : public workflow::MeasurementSink {
 public:
  explicit ProgressSink(StepDisplay display) : d_(display) {}
  workflow::MeasurementSink* inner = nullptr;
  double hole_radius_px = 0;  // drawn radius of a datum hole

  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override;
  void DatumHoleMeasured(const workflow::DatumMeasurement& hole, int done, int planned) override;

 private:
  StepDisplay d_;
};

// What the GUI shows of a session's state (which steps are current, the frames it may export).
SessionSnapshot SnapshotOf(const workflow::CalibrationSession& state);

// What the base page shows of a run of `state` measured with `cfg`; on the virtual cell (`host` not
// null) with the truth report (how far the frame is from the cell's true base).
BaseOutcome OutcomeWithTruth(const workflow::BaseRun& run,
                             const workflow::CalibrationSession& state,
                             const workflow::CellConfig& cfg, devices::VirtualCellHost* host);

// What the export page shows of "write every zone" to `target`.
ZoneWriteReport ZoneReportOf(const workflow::ZoneWriteAttempt& attempt, const std::string& target);

// What the export page shows of a robot write of `frame` to `target`.
RobotWriteReport ReportOf(const workflow::RobotWriteAttempt& attempt,
                          const workflow::FrameRef& frame, const std::string& target);

// The status strip's entry of a device: connected (empty `error`) or failed with `error`.
DeviceStatus StatusOf(bool simulated, const std::string& label, const QString& error);
DeviceKind KindOf(ErrorSource device);
// The strip's entry of each device after the pre-flight contact: connected (with the robot's
// controller state) or what failed.
std::vector<std::pair<DeviceKind, DeviceStatus>> ContactStatuses(
    bool simulated, const devices::ContactReport& report);
// The checks of the Test devices page as the dialog shows them.
std::vector<DeviceCheck> ChecksForDisplay(const std::vector<devices::DeviceCheck>& checks);
// The robot's entry while idle: mode, override, drives, the helper's heartbeat ("T1, override
// 100 %, helper running"), with the full controller state as its detail.
DeviceStatus RobotStatusOf(bool simulated, const std::string& label,
                           const Result<devices::ControllerPoll>& poll);

// The cell's devices as the operator's settings name them: the virtual cell, or a real cell's
// file and addresses; refused (kInvalidArgument, with where to fix it) when the settings mix
// virtual and real devices or break a rule of Settings > Devices.
Result<std::unique_ptr<devices::CellDevices>> OpenCellDevices(const AppSettings& settings);

}  // namespace drillcal::ui
