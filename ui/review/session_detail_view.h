#pragma once

#include "core/session/session_types.h"
#include "core/workflow/session_recording.h"
#include "ui/review/review_tab.h"

#include <QString>
#include <QWidget>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QTextBrowser;

namespace drillcal::ui {

class CameraView;
class LaserFitPlot;
class ResolvePanel;

// One session in detail: its steps (measurement count, verdict of the newest result), the raw
// images of the chosen step as thumbnails (a click shows the image with the stored hole centres in
// a CameraView), the step's results with their diagnostics, the base-detection results side by
// side, the audit log, and the re-solve panel for the base detection.
class SessionDetailView : public ReviewTab {
  Q_OBJECT
 public:
  // Empty until openSession.
  explicit SessionDetailView(QWidget* parent = nullptr);

  // Reads and shows a session (read-only); false with `error` set (and shown) when it cannot be
  // read.
  bool openSession(const QString& path, QString* error);
  // The session on screen (empty before the first openSession).
  QString currentPath() const { return path_; }
  // Shows step `step` (its images and results); false when the session does not plan it.
  bool selectStep(session::Step step);
  // The step on screen.
  std::optional<session::Step> currentStep() const;
  // Writes the report (PDF, report/) of the session on screen to `pdf_path` and says so under
  // the header; false with `error` set (and shown) when it cannot be written.
  bool writeReport(const QString& pdf_path, QString* error);
  // How "Report (PDF)..." asks for the file name (default: a save dialog; empty: cancelled).
  void setReportFileChooser(std::function<QString(const QString& suggested)> chooser) {
    report_chooser_ = std::move(chooser);
  }
  // The report's suggested file: <session>_report.pdf beside the session file.
  static QString SuggestedReportPath(const QString& session_path);
  // Asks where to write a session's report (a save dialog at `suggested`); empty: cancelled.
  static QString AskReportPath(QWidget* parent, const QString& suggested);
  // Shows thumbnail `index` of the current step large; false when out of range.
  bool showImage(int index);
  // Images of the current step (thumbnails).
  int imageCount() const;
  // Results of the current step as listed (oldest first).
  const std::vector<session::ResultRecord>& stepResults() const { return step_results_; }

  // Parts, for keyboard focus and tests.
  QListWidget* stepList() const { return steps_; }
  QListWidget* thumbnailList() const { return thumbs_; }
  CameraView* imageView() const { return image_; }
  // The gauge fit plot (shown for the laser calibration step instead of images).
  LaserFitPlot* laserPlot() const { return laser_; }
  QTextBrowser* resultsBrowser() const { return results_; }
  QTableWidget* sideBySideTable() const { return side_; }
  QTableWidget* auditTable() const { return audit_; }
  // The session's stored cycle times as shown (steps list, header, results of each step).
  const workflow::SessionTimes& cycleTimes() const { return times_; }
  QTabWidget* tabs() const { return tabs_; }
  QPushButton* reportButton() const { return report_button_; }
  QLabel* reportStatus() const { return report_status_; }
  ResolvePanel* resolvePanel() const { return resolve_; }

 public slots:
  // Moves the focus to the re-solve panel (shows the base-detection step first).
  void focusResolve();

 signals:
  // A re-solve stored a new result (the view has already reloaded).
  void resultAdded(const QString& path, qint64 result_id);

 private:
  struct StepImage {
    std::int64_t measurement_id = 0;
    QString caption;
    nlohmann::json payload;
    std::string kind;
  };
  void showStep(int row);
  void fillSideBySide();
  void fillAudit(const std::vector<session::AuditRecord>& audit);

  QString path_;
  std::vector<session::Step> steps_order_;
  std::vector<StepImage> images_;
  std::vector<session::ResultRecord> all_results_;
  std::vector<session::ResultRecord> step_results_;
  std::vector<session::MeasurementRecord> measurements_;
  workflow::SessionTimes times_;  // the stored cycle times (none in older sessions)
  double px_per_mm_ = 0;          // for the drawn hole circles
  double datum_diameter_mm_ = 0;
  double plate_diameter_mm_ = 0;
  std::optional<std::int64_t> highlight_result_;
  QLabel* header_ = nullptr;
  QListWidget* steps_ = nullptr;
  QListWidget* thumbs_ = nullptr;
  CameraView* image_ = nullptr;
  LaserFitPlot* laser_ = nullptr;
  QLabel* image_caption_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTextBrowser* results_ = nullptr;
  QTableWidget* side_ = nullptr;
  QTableWidget* audit_ = nullptr;
  ResolvePanel* resolve_ = nullptr;
  QPushButton* report_button_ = nullptr;
  QLabel* report_status_ = nullptr;
  std::function<QString(const QString&)> report_chooser_;
};

}  // namespace drillcal::ui
