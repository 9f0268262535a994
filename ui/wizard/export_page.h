#pragma once

// Step 5: export. One frame stored in THIS session (chosen from the session's exportable frames;
// default: the best verdict, then least squares) as text in the chosen format (KUKA, ABB, Fanuc,
// JSON, CSV) to copy or save, and "Write to robot": plausibility gate, the operator's
// confirmation of old -> new value, BASE_DATA[n] write with read-back, recorded in the session's
// audit log. The page names the frame's session, run, method, time and verdict.
#include "core/export/frame_writer.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_types.h"

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace drillcal::ui {

class ExportPage : public StepPage {
  Q_OBJECT
 public:
  explicit ExportPage(QWidget* parent = nullptr);
  // The frames of the session in `session_path` that may be exported (newest run first); the
  // frame chosen before stays chosen while it is offered, else `preferred` is chosen.
  void setFrames(const QString& session_path, const std::vector<workflow::ExportCandidate>& frames,
                 const std::optional<workflow::FrameRef>& preferred);
  // Chooses `ref` among the offered frames (false when it is not offered).
  bool selectFrame(const workflow::FrameRef& ref);
  bool hasFrame() const { return chosen_.has_value(); }
  // The chosen frame (nullopt: none; Copy, Save and Write are disabled then).
  const std::optional<workflow::ExportCandidate>& frame() const { return chosen_; }
  // The session the offered frames belong to.
  const QString& sessionPath() const { return session_path_; }
  // Number of frames offered.
  int frameCount() const { return static_cast<int>(frames_.size()); }
  robot_export::ExportFormat format() const;
  void setFormat(robot_export::ExportFormat f);
  // The text shown for the current format (empty when there is none).
  QString exportText() const;
  // The description of the chosen frame shown on the page (session, run, method, time, verdict).
  QString frameText() const;
  // Shows the outcome of "Write to robot".
  void showWriteReport(const RobotWriteReport& report);
  // Marks the export as saved to `path`.
  void showSaved(const QString& path);
  // An engineer's override of the plausibility gate, used by the next robot write.
  void setGateOverride(const std::optional<robot_export::Override>& o) { gate_override_ = o; }
  const std::optional<robot_export::Override>& gateOverride() const { return gate_override_; }
  QString outcomeText() const;
  QPushButton* copyButton() const { return copy_; }
  // "Write every zone" (a zoned part only: shown when the session's frames are of zones): the
  // newest frame of every zone, each to its own BASE_DATA[n], one sign-off for all.
  QPushButton* writeZonesButton() const { return write_zones_; }
  // Shows the outcome of "Write every zone": per zone its base, value before, value written and
  // read-back, or which zone failed and which were written.
  void showZoneWriteReport(const ZoneWriteReport& report);
  QPushButton* saveButton() const { return save_; }
  // "Finish session and write the report (PDF)...": enabled once every planned step of the
  // session is completed (setSessionComplete); pressed, it asks finishRequested.
  QPushButton* finishButton() const { return finish_; }
  void setSessionComplete(bool complete);

 signals:
  // "Write to robot" pressed (the wizard sends the order).
  void writeRequested();
  // "Write every zone" pressed.
  void zonesWriteRequested();
  // "Finish session and write the report (PDF)..." pressed (the wizard asks for the file).
  void finishRequested();
  // "Save to file..." chose `path` and the text was written there.
  void saved(const QString& path, const QString& format);

 private:
  void choose(int index);
  void refreshText();
  void saveToFile();
  std::optional<robot_export::ExportRequest> request() const;

  QComboBox* format_ = nullptr;
  QComboBox* frame_choice_ = nullptr;
  QPlainTextEdit* text_ = nullptr;
  QLabel* frame_ = nullptr;
  QLabel* outcome_ = nullptr;
  QPushButton* copy_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* write_zones_ = nullptr;
  QPushButton* finish_ = nullptr;
  bool complete_ = false;  // every planned step of the session is completed
  QString session_path_;
  std::vector<workflow::ExportCandidate> frames_;
  std::optional<workflow::ExportCandidate> chosen_;
  bool operator_chose_ = false;  // chosen_ was picked by the operator (kept across new runs)
  std::optional<robot_export::Override> gate_override_;
};

}  // namespace drillcal::ui
