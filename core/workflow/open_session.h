#pragma once

// One session file open for measuring, with everything that belongs to it: the writer, the
// session's state (CalibrationSession) and the runner that records its steps (SessionRunner).
// Created or resumed as one object and closed as one, so nothing of one session can reach the next
// (the "previous session's frame" defect). The GUI's worker and `drillcal-cli simulate` open
// sessions through it.
#include "core/common/result.h"
#include "core/session/session_types.h"
#include "core/session/session_writer.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/session_runner.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// A new session as the operator starts it.
struct NewSession {
  std::string cell, workpiece, operator_name;
  // What the session records of the cell (devices::CellDevices::SessionDeviceConfig).
  nlohmann::json device_config = nlohmann::json::object();
  std::vector<session::Step> planned_steps = {
      session::Step::kPositionCalibration, session::Step::kDirectionCalibration,
      session::Step::kLaserCalibration,    session::Step::kLaserZeroing,
      session::Step::kBaseDetection,       session::Step::kExport};
};

// What a robot write of a stored frame did.
struct RobotWriteAttempt {
  Result<robot_export::RobotWriteOutcome> outcome =
      MakeError(ErrorCode::kRefused, "Nothing was written.");
  int base_index = 0;         // BASE_DATA[n] of the frame (0 when the request was refused)
  Acceptance verdict;         // the export verdict (the frame's with the plausibility gate's)
  bool gate_refused = false;  // the plausibility gate refused (an engineer may override)
  bool cancelled = false;     // the operator cancelled in the confirmation
  std::string session_note;   // the write succeeded but the session could not record it
};

class OpenSession {
 public:
  // A new session file at `path` (its folder is created) measured with `cfg`. Refused when the
  // cell configuration is for another cell (`config_cell`, a real cell file's cell_name; empty:
  // any cell) than `request.cell`.
  static Result<std::unique_ptr<OpenSession>> Create(const std::string& path,
                                                     const NewSession& request,
                                                     const CellConfig& cfg,
                                                     const std::string& config_cell = {});
  // The session at `path`, its stored steps restored, measured on with `cfg`; the resume is
  // audited with `software_version`.
  static Result<std::unique_ptr<OpenSession>> Resume(const std::string& path, const CellConfig& cfg,
                                                     const std::string& software_version);
  ~OpenSession();
  OpenSession(const OpenSession&) = delete;
  OpenSession& operator=(const OpenSession&) = delete;

  const std::string& path() const { return path_; }
  const std::string& who() const { return who_; }  // the session's operator
  CalibrationSession& state() { return *state_; }
  SessionRunner& runner() { return *runner_; }
  session::SessionWriter& writer() { return *writer_; }
  // What was stored when the session was resumed (null for a new session).
  std::shared_ptr<const RestoredSession> restored() const { return restored_; }

  // An export of this session saved to `file` as `format`: audited, the export step completed.
  // Refused when `session_path` (what the exporting screen shows) is not this session.
  Status RecordExportSaved(const std::string& file, const std::string& format,
                           const std::string& session_path);
  // Writes frame `ref` of this session (refused unless `session_path`, what the screen shows, is
  // this session and `ref` one of its export candidates) through `writer`: first `may_write` (the
  // controller allows a write now; a refusal is audited), then the verified write (gate, value held
  // now, `confirm`, write, read back, all audited); on success the export step is completed.
  RobotWriteAttempt WriteToRobot(robot_export::FrameWriter& writer, const std::string& session_path,
                                 const FrameRef& ref,
                                 const std::optional<robot_export::Override>& gate_override,
                                 const robot_export::ConfirmWrite& confirm,
                                 const std::function<Status()>& may_write);
  // Ends the session (the operator's "Finish session"): refused, and nothing changes, unless
  // `session_path` (what the screen shows) is this session and every planned step is completed
  // (the export saved or written); then "session finished" is audited and the file closed, its
  // journal folded back: the file alone holds the session and its hash is final (the report's
  // SHA-256 is of this file). After success only path() may be used.
  Status Finish(const std::string& session_path);
  // Closes the file (every row is already committed).
  Status Close();

 private:
  OpenSession() = default;
  std::unique_ptr<session::SessionWriter> writer_;
  std::unique_ptr<CalibrationSession> state_;
  std::unique_ptr<SessionRunner> runner_;  // after state_ and writer_: destroyed first
  std::shared_ptr<const RestoredSession> restored_;
  std::string who_;
  std::string path_;  // kept for path() after Finish()
};

}  // namespace drillcal::workflow
