#include "core/workflow/open_session.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/export_text.h"
#include "core/export/plausibility_gate.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"

#include <filesystem>
#include <system_error>

namespace drillcal::workflow {
OpenSession::~OpenSession() {
  runner_.reset();
  if (writer_) (void)writer_->Close();
}

Result<std::unique_ptr<OpenSession>> OpenSession::Create(const std::string& path,
                                                         const NewSession& request,
                                                         const CellConfig& cfg,
                                                         const std::string& config_cell) {
  // The session is filed under the cell the configuration file is for.
  const std::string for_cell = robot_export::text::Trim(config_cell);
  if (!for_cell.empty() && for_cell != robot_export::text::Trim(request.cell))
    return MakeError(ErrorCode::kInvalidArgument,
                     "The cell configuration file is for cell \"" + config_cell +
                         "\", but the session was started for cell \"" + request.cell +
                         "\": choose that cell on the start page (File > Settings > Devices > "
                         "Cell name) or use that cell's configuration file.");
  session::SessionMetadata meta;
  meta.cell = request.cell;
  meta.workpiece = request.workpiece;
  meta.operator_name = request.operator_name;
  meta.device_config = request.device_config;
  meta.planned_steps = request.planned_steps;
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);  // a failure is the writer's error below
  auto w = session::SessionWriter::Create(path, meta);
  if (!w) return w.error();
  std::unique_ptr<OpenSession> s(new OpenSession());
  s->writer_ = std::move(*w);
  s->path_ = s->writer_->path();
  s->who_ = request.operator_name;
  s->state_ = std::make_unique<CalibrationSession>(s->writer_->path(), cfg);
  s->runner_ = std::make_unique<SessionRunner>(*s->state_, s->writer_.get(), s->who_);
  return s;
}

Result<std::unique_ptr<OpenSession>> OpenSession::Resume(const std::string& path,
                                                         const CellConfig& cfg,
                                                         const std::string& software_version) {
  std::shared_ptr<RestoredSession> restored;
  {
    auto reader = session::SessionReader::Open(path);
    if (!reader) return reader.error();
    auto r = RestoreSession(**reader);
    if (!r) return r.error();
    restored = std::make_shared<RestoredSession>(std::move(*r));
  }
  auto w = session::SessionWriter::Open(path);
  if (!w) return w.error();
  std::unique_ptr<OpenSession> s(new OpenSession());
  s->writer_ = std::move(*w);
  s->path_ = s->writer_->path();
  s->who_ = restored->session.metadata.operator_name;
  s->state_ = std::make_unique<CalibrationSession>(
      CalibrationSession::Resumed(s->writer_->path(), *restored, cfg));
  s->runner_ = std::make_unique<SessionRunner>(*s->state_, s->writer_.get(), s->who_);
  if (auto a = s->writer_->Audit(s->who_, std::nullopt,
                                 "session resumed in drillcal " + software_version,
                                 {{"resume", restored->resume.message}});
      !a)
    return a.error();
  // What an interrupted step 4 keeps (or why it does not).
  const CalibrationSession& st = *s->state_;
  if (const std::string kept = st.KeptHolesSummary(); !kept.empty()) {
    std::vector<std::int64_t> kept_ids;
    for (const DatumMeasurement& d : st.kept_holes()) kept_ids.push_back(d.measurement_id);
    if (auto a = s->writer_->Audit(s->who_, session::Step::kBaseDetection, kept,
                                   {{"kept_measurements", kept_ids}});
        !a)
      return a.error();
  }
  s->restored_ = std::move(restored);
  return s;
}

Status OpenSession::RecordExportSaved(const std::string& file, const std::string& format,
                                      const std::string& session_path) {
  if (session_path != path())
    return MakeError(ErrorCode::kRefused,
                     "The export was not of the open session, so it was not recorded.");
  auto a = writer_->Audit(who_, session::Step::kExport, "export (" + format + ") saved to " + file,
                          {{"format", format}, {"file", file}});
  if (!a) return a.error();
  return writer_->MarkStepCompleted(session::Step::kExport, who_);
}

RobotWriteAttempt OpenSession::WriteToRobot(
    robot_export::FrameWriter& writer, const std::string& session_path, const FrameRef& ref,
    const std::optional<robot_export::Override>& gate_override,
    const robot_export::ConfirmWrite& confirm, const std::function<Status()>& may_write) {
  RobotWriteAttempt a;
  auto request = state_->RobotWriteRequestFor(session_path, ref, gate_override, who_);
  if (!request) {
    a.outcome = request.error();
    return a;
  }
  const robot_export::RobotWriteRequest& rq = *request;
  a.base_index = rq.frame.base_index;
  const robot_export::PlausibilityCheck gate =
      robot_export::CheckPlausibility(rq.frame.actual_from_nominal, rq.limits);
  a.verdict = robot_export::ExportVerdict(rq.frame_acceptance, gate, gate_override);
  session::SessionAuditSink audit(*writer_);
  if (Status may = may_write ? may_write() : Status(Ok{}); !may) {
    (void)audit.Record(who_, "robot write refused: " + may.error().message,
                       {{"base_index", rq.frame.base_index}});
    a.outcome = may.error();
    return a;
  }
  bool asked = false;
  auto ask = [&](const robot_export::WritePreview& preview) {
    asked = true;
    return confirm ? confirm(preview) : false;
  };
  a.outcome = robot_export::WriteBaseToRobot(writer, rq, audit, ask);
  if (!a.outcome) {
    const bool refused = a.outcome.error().code == ErrorCode::kRefused;
    a.gate_refused = refused && !gate.within && !gate_override;
    a.cancelled = refused && asked;
    return a;
  }
  a.verdict = a.outcome->verdict;
  if (auto s = writer_->MarkStepCompleted(session::Step::kExport, who_); !s)
    a.session_note = "The session could not mark the export completed: " + s.error().message;
  return a;
}

Status OpenSession::Finish(const std::string& session_path) {
  if (!writer_)
    return MakeError(ErrorCode::kRefused, DRILLCAL_TEXT("The session is already finished."));
  if (session_path != path())
    return MakeError(ErrorCode::kRefused,
                     Format(DRILLCAL_TEXT("The session to finish (%s) is not the open session "
                                          "(%s): nothing was finished."),
                            session_path.c_str(), path().c_str()));
  auto point = writer_->Resume();
  if (!point) return point.error();
  if (!point->complete) {
    if (point->step == session::Step::kExport)
      return MakeError(ErrorCode::kRefused,
                       DRILLCAL_TEXT("The session cannot be finished before its frame is saved "
                                     "to a file or written to the robot (step 5)."));
    return MakeError(ErrorCode::kRefused,
                     Format(DRILLCAL_TEXT("The session cannot be finished: its planned step %s "
                                          "is not completed."),
                            point->step ? session::StepName(*point->step) : "?"));
  }
  if (auto a = writer_->Audit(who_, std::nullopt, "session finished",
                              {{"planned_steps_completed", true}});
      !a)
    return a.error();
  Status closed = Close();
  writer_.reset();
  return closed;
}

Status OpenSession::Close() {
  runner_.reset();
  return writer_ ? writer_->Close() : Status(Ok{});
}

}  // namespace drillcal::workflow
