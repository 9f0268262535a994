#pragma once

#include "ui/session_request.h"

#include <QDateTime>
#include <QString>
#include <QWidget>

#include <optional>

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace drillcal::ui {

// An interrupted session that can be resumed.
struct ResumableSession {
  QString id;           // session id understood by core/session
  QString description;  // "Cell 3 / wing panel 17, step 4 of 5, operator J. Doe"
  QDateTime last_change;
};

// Start screen: start a new session (cell, workpiece, operator), resume an interrupted one
// (shown only when one exists) or open a saved session for review. It only emits requests; the
// wizard (ui/wizard/wizard.cpp) acts on them.
class StartPage : public QWidget {
  Q_OBJECT
 public:
  explicit StartPage(QWidget* parent = nullptr);

  // Cells offered in the cell box (editable), with `current` selected.
  void setCells(const QStringList& cells, const QString& current);
  // Offers `session` for resuming, or hides the resume box when empty.
  void setResumableSession(const std::optional<ResumableSession>& session);
  // True while the resume box is shown.
  bool offersResume() const;
  // Prefills the form (e.g. the last operator).
  void setRequest(const NewSessionRequest& request);
  // The form's current values (trimmed).
  NewSessionRequest request() const;
  // A line under the form: what the workflow is doing or why a session could not start
  // (`error` shows it in red); empty hides it.
  void setMessage(const QString& text, bool error = false);
  QString message() const;
  // "Run head check" (disabled while one runs).
  QPushButton* headCheckButton() const { return head_check_; }

 signals:
  // "Start new session" with all three fields filled.
  void newSessionRequested(const drillcal::ui::NewSessionRequest& request);
  // "Resume" of the offered session.
  void resumeRequested(const QString& session_id);
  // "Open a saved session for review".
  void reviewRequested();
  // "Run head check" for the chosen cell (by the operator typed in, if any).
  void headCheckRequested(const QString& cell, const QString& operator_name);

 private:
  void updateStartEnabled();

  QPushButton* head_check_ = nullptr;
  QComboBox* cell_ = nullptr;
  QLineEdit* workpiece_ = nullptr;
  QLineEdit* operator_ = nullptr;
  QPushButton* start_ = nullptr;
  QLabel* start_hint_ = nullptr;
  QLabel* message_ = nullptr;
  QGroupBox* resume_box_ = nullptr;
  QLabel* resume_text_ = nullptr;
  QPushButton* resume_ = nullptr;
  QString resume_id_;
};

}  // namespace drillcal::ui
