#pragma once

#include "core/session/session_resolve.h"
#include "ui/auth/sign_in.h"

#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <cstdint>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace drillcal::ui {

// What a re-solve on the worker thread produced (error empty on success).
struct ResolveJobResult {
  session::ResolveOutcome outcome;
  QString error;
};

// Re-solve of a stored base detection with other options (core ResolveBaseDetection, run off the
// GUI thread): method, hole sigma, robust loss, which datum holes are check holes and whether the
// program holes' errors are predicted. Each re-solve asks for an engineer's sign-in
// (docs/ROLES.md); the verified name and role go into the audit record. The new result is appended
// to the session; the old ones stay.
class ResolvePanel : public QWidget {
  Q_OBJECT
 public:
  // Disabled until setSession names a file.
  explicit ResolvePanel(QWidget* parent = nullptr);

  // Starts from the options of the session's newest base-detection result (hole ids from its
  // residuals); an empty path disables the panel.
  void setSession(const QString& path);
  // The request the widgets describe now (method, options, check holes, engineer).
  session::ResolveRequest request() const;
  // The open session cannot take a new result (a read-only copy from the plant database):
  // `reason` says why and what to do; the panel shows it and re-solves nothing. Kept while the
  // same session is reloaded; an empty reason lifts it.
  void setReadOnly(const QString& reason);
  QString readOnlyReason() const { return read_only_; }
  // True while a re-solve runs.
  bool busy() const { return running_; }
  // The last outcome message (success or the reason it failed).
  QString message() const;

  // Widgets, for keyboard focus and tests.
  QComboBox* methodCombo() const { return method_; }
  QDoubleSpinBox* sigmaSpin() const { return sigma_; }
  QCheckBox* robustCheck() const { return robust_; }
  QDoubleSpinBox* lossScaleSpin() const { return loss_scale_; }
  QCheckBox* programCheck() const { return program_; }
  // The engineer who signed in for the last re-solve (read-only; empty before).
  QLineEdit* engineerEdit() const { return engineer_; }
  // Answers the sign-in instead of the login dialog (tests).
  void setSignInHandler(SignInHandler handler) { sign_in_handler_ = std::move(handler); }
  QPushButton* resolveButton() const { return run_; }
  // The check-box of hole `id` ("check hole"), nullptr when the session has no such hole.
  QCheckBox* checkHoleBox(const QString& id) const;

 public slots:
  // Asks for an engineer's sign-in, then runs the re-solve (off the GUI thread); ignored while one
  // runs; nothing is re-solved without a verified engineer or administrator.
  void start();

 signals:
  // A re-solve stored result `result_id` in `path`.
  void resolved(const QString& path, qint64 result_id);
  // A re-solve failed; nothing was stored.
  void failed(const QString& message);

 private:
  void finished();
  void updateEnabled();

  QString path_;
  std::vector<Eigen::Vector3d> program_holes_;  // inherited targets_nominal
  session::ResolveRequest base_;                // inherited request (limits, loss scale, ...)
  QString inherit_error_;  // the stored result could not be read back: no re-solve from it
  QString read_only_;      // why the session cannot be written (empty: it can)
  QComboBox* method_ = nullptr;
  QDoubleSpinBox* sigma_ = nullptr;
  QCheckBox* robust_ = nullptr;
  QComboBox* loss_ = nullptr;
  QDoubleSpinBox* loss_scale_ = nullptr;
  QCheckBox* program_ = nullptr;
  QWidget* holes_box_ = nullptr;
  QGridLayout* holes_layout_ = nullptr;
  std::vector<QCheckBox*> hole_checks_;
  QLineEdit* engineer_ = nullptr;
  SignInHandler sign_in_handler_;
  QPushButton* run_ = nullptr;
  QLabel* message_ = nullptr;
  QFutureWatcher<ResolveJobResult> watcher_;
  bool running_ = false;  // from start() until finished() (the future ends before that call)
};

}  // namespace drillcal::ui
