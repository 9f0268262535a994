#pragma once

#include "core/session/session_library.h"
#include "ui/review/review_data.h"
#include "ui/review/review_tab.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QTableWidget;

namespace drillcal::ui {

// Two sessions side by side: their compensation frames (X Y Z A B C) and the difference B - A,
// the per-hole residuals, and the calibration parameters (pixel scale, spindle position, camera
// rotation theta, laser beam angle, s_z0) with their differences; all as stored in the sessions.
class CompareView : public ReviewTab {
  Q_OBJECT
 public:
  // Empty until two sessions are chosen.
  explicit CompareView(QWidget* parent = nullptr);

  // Sessions the two choosers offer (readable ones only).
  void setSessions(const std::vector<session::SessionListing>& sessions);
  // Compares the sessions at `a` and `b` (also picks them in the choosers); false with `error` set
  // when one cannot be read or has no base-detection result of the chosen method.
  bool compare(const QString& a, const QString& b, QString* error = nullptr);
  // The frames on screen (A, B), when the last compare succeeded.
  const std::optional<review::StoredFrame>& frameA() const { return a_; }
  const std::optional<review::StoredFrame>& frameB() const { return b_; }

  // Parts, for keyboard focus and tests.
  QComboBox* sessionACombo() const { return session_a_; }
  QComboBox* sessionBCombo() const { return session_b_; }
  QComboBox* methodCombo() const { return method_; }
  QTableWidget* frameTable() const { return frames_; }
  QTableWidget* residualTable() const { return residuals_; }
  QTableWidget* calibrationTable() const { return calibration_; }
  QLabel* summaryLabel() const { return summary_; }

 private:
  void recompare();
  void clearTables(const QString& why);

  QComboBox* session_a_ = nullptr;
  QComboBox* session_b_ = nullptr;
  QComboBox* method_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* frames_ = nullptr;
  QTableWidget* residuals_ = nullptr;
  QTableWidget* calibration_ = nullptr;
  std::optional<review::StoredFrame> a_, b_;
  bool filling_ = false;
};

}  // namespace drillcal::ui
