#pragma once

// Step 5: export. The compensation frame of step 4 as text in the chosen format (KUKA, ABB,
// Fanuc, JSON, CSV) to copy or save, and "Write to robot": plausibility gate, BASE_DATA[n]
// write with read-back, recorded in the session's audit log.
#include "core/export/frame_writer.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_types.h"

#include <optional>

class QComboBox;
class QLabel;
class QPlainTextEdit;

namespace drillcal::ui {

class ExportPage : public StepPage {
  Q_OBJECT
 public:
  explicit ExportPage(QWidget* parent = nullptr);
  // The frame to export: `method`'s result of `outcome`; `comment` goes into the text.
  void setFrame(const BaseOutcome& outcome, BaseMethod method, const QString& comment);
  bool hasFrame() const { return request_.has_value(); }
  // Removes the frame (its base detection is out of date) and the outcome shown.
  void clearFrame();
  // The export request shown (nullopt before step 4).
  const std::optional<robot_export::ExportRequest>& request() const { return request_; }
  robot_export::ExportFormat format() const;
  void setFormat(robot_export::ExportFormat f);
  // The text shown for the current format (empty when there is none).
  QString exportText() const;
  // Shows the outcome of "Write to robot".
  void showWriteReport(const RobotWriteReport& report);
  // Marks the export as saved to `path`.
  void showSaved(const QString& path);
  // An engineer's override of the plausibility gate, used by the next robot write.
  void setGateOverride(const std::optional<robot_export::Override>& o) { gate_override_ = o; }
  const std::optional<robot_export::Override>& gateOverride() const { return gate_override_; }
  QString outcomeText() const;

 signals:
  // "Write to robot" pressed (the wizard builds the request).
  void writeRequested();
  // "Save to file..." chose `path` and the text was written there.
  void saved(const QString& path, const QString& format);

 private:
  void refreshText();
  void saveToFile();

  QComboBox* format_ = nullptr;
  QPlainTextEdit* text_ = nullptr;
  QLabel* frame_ = nullptr;
  QLabel* outcome_ = nullptr;
  std::optional<robot_export::ExportRequest> request_;
  std::optional<robot_export::Override> gate_override_;
};

}  // namespace drillcal::ui
