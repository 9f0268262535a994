#pragma once

// The frame every wizard page shares: what to do (one or two sentences) with a picture of the
// setup, the page's own content, a Capture/Measure button with progress and errors, and the
// step's green/amber/red verdict with its reasons. Next is allowed once the verdict is green or
// amber, or after an engineer accepted a red one ("Accept anyway (engineer)").
#include "core/basedetect/acceptance.h"
#include "ui/main_window.h"

#include <QWidget>

#include <optional>

class QBoxLayout;
class QLabel;
class QPushButton;

namespace drillcal::ui {

class SetupPicture;

class StepPage : public QWidget {
  Q_OBJECT
 public:
  // `instruction`: what the operator does; `action`: the text of the measure button.
  StepPage(WizardStep step, const QString& instruction, const QString& action,
           QWidget* parent = nullptr);

  WizardStep step() const { return step_; }
  // The page's content area (left to right).
  QBoxLayout* contentLayout() const { return content_; }
  // The row of the step's buttons (measure, cancel, message, return, override), left to right.
  QBoxLayout* actionsLayout() const { return actions_; }
  QPushButton* measureButton() const { return measure_; }
  QPushButton* overrideButton() const { return override_; }
  QPushButton* returnButton() const { return return_; }
  QPushButton* cancelButton() const { return cancel_; }

  // While busy the measure button is disabled and `text` shows what the step does.
  void setBusy(bool busy, const QString& text = {});
  // Whether the measure button can be used at all (e.g. export: only with a frame); `why` is its
  // tooltip while it cannot.
  void setActionAvailable(bool available, const QString& why = {});
  // The result shown no longer answers what the page is set to (e.g. another method chosen):
  // Next is blocked with `reason` until the step is run again or the choice is undone (empty:
  // not stale).
  void setStale(const QString& reason);
  bool stale() const { return !stale_.isEmpty(); }
  bool isBusy() const { return busy_; }
  // Shows the step's failure (the device's or procedure's sentence); the step can be repeated.
  // `cancelled`: the step was cancelled (or a motion declined); the message then ends with which
  // button repeats it.
  void showError(const QString& message, bool cancelled = false);
  // Shows a note the operator should read before running the step (amber; the step can run).
  void showNote(const QString& message);
  // The message line (progress, error or empty).
  QString message() const;
  // Shows the verdict (nullopt: no result yet) and clears an earlier override.
  void setAcceptance(const std::optional<Acceptance>& acceptance);
  const std::optional<Acceptance>& acceptance() const { return acceptance_; }
  // The step stopped with the robot at `now`, `distance_mm` / `rotation_deg` away from where the
  // step started: says so and offers "Return to start pose" (nullopt hides it).
  void showRobotAway(const std::optional<QString>& where);
  // Records that `engineer` accepted the verdict (shown on the page).
  void markOverridden(const QString& engineer, const QString& reason);
  bool overridden() const { return overridden_; }
  // True when Next may leave this page.
  bool acceptable() const;
  // Why Next is disabled (empty when acceptable).
  QString blockReason() const;

 signals:
  void measureRequested();
  void cancelRequested();
  void overrideRequested();
  // "Return to start pose" pressed.
  void returnRequested();
  // acceptable() or blockReason() may have changed.
  void acceptabilityChanged();

 protected:
  // Short pages (1280x800 windows) hide the set-up picture: the measurement needs the room.
  void resizeEvent(QResizeEvent* event) override;

 private:
  void refreshVerdict();

  WizardStep step_;
  QBoxLayout* content_ = nullptr;
  QBoxLayout* actions_ = nullptr;
  QPushButton* measure_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* override_ = nullptr;
  QPushButton* return_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* away_ = nullptr;
  SetupPicture* picture_ = nullptr;
  QLabel* verdict_ = nullptr;
  bool busy_ = false;
  bool available_ = true;
  QString stale_;
  QString action_tip_;
  bool overridden_ = false;
  QString override_text_;
  std::optional<Acceptance> acceptance_;
};

// HTML of a verdict: coloured name and the reasons.
QString VerdictHtml(const Acceptance& a);
// Colour of a verdict (green, amber, red).
QColor VerdictColour(Verdict v);
// The name of a verdict in the interface language ("green", "amber", "red"; the session and the
// audit log keep VerdictName's English word).
QString VerdictText(Verdict v);
// The step-list mark of a verdict.
StepMark MarkOf(Verdict v);

}  // namespace drillcal::ui
