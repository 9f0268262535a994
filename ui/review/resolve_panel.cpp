#include "ui/review/resolve_panel.h"

#include "core/codec/json_codec.h"

#include "i18n/language.h"
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace drillcal::ui {

ResolvePanel::ResolvePanel(QWidget* parent) : QWidget(parent) {
  auto* box = new QGroupBox(tr("Re-solve the base detection (Ctrl+R)"), this);
  method_ = new QComboBox(box);
  method_->addItem(tr("least squares (lsq)"), QStringLiteral("lsq"));
  method_->addItem(tr("direct, three holes"), QStringLiteral("direct"));
  method_->addItem(tr("two-hole with surface normal"), QStringLiteral("two-hole"));
  sigma_ = new QDoubleSpinBox(box);
  sigma_->setRange(0.0, 1.0);
  sigma_->setDecimals(4);
  sigma_->setSingleStep(0.005);
  sigma_->setSuffix(QStringLiteral(" mm"));
  sigma_->setToolTip(
      tr("Per-axis 1-sigma uncertainty of each measured hole; 0 switches the "
         "uncertainty and the predicted program-hole errors off."));
  robust_ = new QCheckBox(tr("Robust &loss (lsq only)"), box);
  robust_->setToolTip(tr("Ceres refinement of the least-squares frame with a robust loss."));
  loss_ = new QComboBox(box);
  loss_->addItem(QStringLiteral("Huber"), static_cast<int>(RobustLoss::kHuber));
  loss_->addItem(QStringLiteral("Cauchy"), static_cast<int>(RobustLoss::kCauchy));
  loss_scale_ = new QDoubleSpinBox(box);
  loss_scale_->setRange(0.001, 10.0);
  loss_scale_->setDecimals(3);
  loss_scale_->setSingleStep(0.01);
  loss_scale_->setValue(0.05);
  loss_scale_->setSuffix(QStringLiteral(" mm"));
  program_ = new QCheckBox(tr("Error at the &program's holes"), box);
  program_->setToolTip(tr("Predict the error of the frame at the program's holes."));
  holes_box_ = new QWidget(box);
  holes_layout_ = new QGridLayout(holes_box_);
  holes_layout_->setContentsMargins(0, 0, 0, 0);
  engineer_ = new QLineEdit(box);
  engineer_->setReadOnly(true);
  engineer_->setPlaceholderText(tr("signed in when you re-solve (audit log)"));
  run_ = new QPushButton(tr("&Re-solve"), box);
  message_ = new QLabel(box);
  message_->setWordWrap(true);
  message_->setMinimumWidth(160);  // wraps instead of widening the panel
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // Narrow enough for the session view at 1280 px: the loss's settings on their own row.
  auto* loss_row = new QHBoxLayout;
  loss_row->addWidget(loss_);
  loss_row->addWidget(new QLabel(tr("scale"), box));
  loss_row->addWidget(loss_scale_);
  loss_row->addStretch(1);
  auto* form = new QFormLayout;
  form->addRow(tr("&Method:"), method_);
  form->addRow(tr("Hole &sigma:"), sigma_);
  // The check boxes without a label span the form: the panel is only as wide as the widest of
  // them or of a label and its field (the session view at 1280 px, in German too).
  form->addRow(robust_);
  form->addRow(tr("Loss:"), loss_row);
  form->addRow(tr("Check holes:"), holes_box_);
  form->addRow(program_);
  form->addRow(tr("&Engineer:"), engineer_);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_);
  run_row->addStretch(1);
  auto* v = new QVBoxLayout(box);
  v->addLayout(form);
  v->addLayout(run_row);
  v->addWidget(message_);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(box);

  connect(method_, &QComboBox::currentIndexChanged, this, &ResolvePanel::updateEnabled);
  connect(robust_, &QCheckBox::toggled, this, &ResolvePanel::updateEnabled);
  connect(sigma_, &QDoubleSpinBox::valueChanged, this, &ResolvePanel::updateEnabled);
  connect(run_, &QPushButton::clicked, this, &ResolvePanel::start);
  connect(&watcher_, &QFutureWatcher<ResolveJobResult>::finished, this, &ResolvePanel::finished);
  setSession(QString());
}

void ResolvePanel::setSession(const QString& path) {
  if (path != path_) {
    message_->clear();  // a reload after a re-solve keeps its outcome shown
    read_only_.clear();
  }
  path_ = path;
  base_ = session::ResolveRequest{};
  program_holes_.clear();
  for (QCheckBox* c : hole_checks_) delete c;
  hole_checks_.clear();
  std::vector<std::string> ids, checks;
  inherit_error_.clear();
  QStringList inherit_notes;
  if (!path.isEmpty()) {
    auto reader = session::SessionReader::Open(path.toStdString());
    if (reader) {
      if (auto latest = (*reader)->LatestResult(session::Step::kBaseDetection)) {
        // The same starting point as `session resolve`; bad stored data is said, not ignored.
        std::vector<std::string> notes;
        if (auto inherit = session::ResolveRequestFor(*latest, &notes)) {
          base_ = *inherit;
          checks = base_.check_ids;
        } else {
          inherit_error_ = i18n::CoreText(inherit.error().message);
        }
        for (const auto& n : notes) inherit_notes << i18n::CoreText(n);
        if (auto s = codec::FromJson<BaseDetectionSummary>(latest->summary, "summary")) {
          for (const auto& r : s->residuals) ids.push_back(r.id);
          for (const auto& r : s->check_residuals) ids.push_back(r.id);
        }
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  program_holes_ = base_.options.targets_nominal;
  int col = 0;
  for (const auto& id : ids) {
    auto* c = new QCheckBox(QString::fromStdString(id), holes_box_);
    c->setObjectName(QString::fromStdString(id));
    c->setToolTip(tr("Checked: %1 is measured but kept out of the fit (a check hole).")
                      .arg(QString::fromStdString(id)));
    c->setChecked(std::find(checks.begin(), checks.end(), id) != checks.end());
    holes_layout_->addWidget(c, col / 4, col % 4);  // four per row: the panel fits at 1280 px
    ++col;
    hole_checks_.push_back(c);
  }
  const QString m = QString::fromLatin1(BaseMethodName(base_.options.method));
  method_->setCurrentIndex(std::max(0, method_->findData(m)));
  sigma_->setValue(base_.options.hole_sigma_mm);
  robust_->setChecked(base_.options.loss != RobustLoss::kNone);
  if (base_.options.loss != RobustLoss::kNone)
    loss_->setCurrentIndex(loss_->findData(static_cast<int>(base_.options.loss)));
  loss_scale_->setValue(base_.options.loss_scale_mm);
  program_->setChecked(!program_holes_.empty());
  program_->setText(program_holes_.empty()
                        ? tr("Error at the program's holes (none stored)")
                        : tr("Error at the &program's %1 holes").arg(program_holes_.size()));
  if (!read_only_.isEmpty())
    message_->setText(read_only_);
  else if (!inherit_error_.isEmpty())
    message_->setText(tr("This session's result cannot be re-solved: %1").arg(inherit_error_));
  else if (!inherit_notes.isEmpty() && message_->text().isEmpty())
    message_->setText(inherit_notes.join(QLatin1Char('\n')));
  updateEnabled();
}

QCheckBox* ResolvePanel::checkHoleBox(const QString& id) const {
  for (QCheckBox* c : hole_checks_)
    if (c->objectName() == id) return c;
  return nullptr;
}

session::ResolveRequest ResolvePanel::request() const {
  session::ResolveRequest r = base_;
  auto method = ParseBaseMethod(method_->currentData().toString().toStdString());
  r.options.method = method.value_or(BaseMethod::kLeastSquares);
  r.options.hole_sigma_mm = sigma_->value();
  const bool lsq = r.options.method == BaseMethod::kLeastSquares;
  if (lsq && robust_->isChecked()) {
    r.options.ceres_refine = true;
    r.options.loss = static_cast<RobustLoss>(loss_->currentData().toInt());
    r.options.loss_scale_mm = loss_scale_->value();
  } else {
    r.options.loss = RobustLoss::kNone;
    if (!lsq) r.options.ceres_refine = false;
  }
  r.options.targets_nominal =
      program_->isChecked() ? program_holes_ : std::vector<Eigen::Vector3d>{};
  r.check_ids.clear();
  for (QCheckBox* c : hole_checks_)
    if (c->isChecked()) r.check_ids.push_back(c->objectName().toStdString());
  r.who = engineer_->text().trimmed().toStdString();
  r.open.who = r.who;
  return r;
}

void ResolvePanel::updateEnabled() {
  const bool have = !path_.isEmpty();
  const bool lsq = method_->currentData().toString() == QStringLiteral("lsq");
  for (QWidget* w : std::initializer_list<QWidget*>{method_, sigma_, engineer_, holes_box_})
    w->setEnabled(have && !busy());
  robust_->setEnabled(have && lsq && !busy());
  loss_->setEnabled(have && lsq && robust_->isChecked() && !busy());
  loss_scale_->setEnabled(loss_->isEnabled());
  program_->setEnabled(have && !program_holes_.empty() && sigma_->value() > 0 && !busy());
  run_->setEnabled(have && !busy() && inherit_error_.isEmpty() && read_only_.isEmpty());
  run_->setToolTip(!read_only_.isEmpty() ? read_only_
                   : !inherit_error_.isEmpty()
                       ? inherit_error_
                       : tr("Asks for an engineer's sign-in: the re-solve is recorded in the audit "
                            "log with the name and role."));
}

void ResolvePanel::setReadOnly(const QString& reason) {
  read_only_ = reason;
  if (!reason.isEmpty()) message_->setText(reason);
  updateEnabled();
}

void ResolvePanel::start() {
  if (path_.isEmpty() || busy()) return;
  if (!read_only_.isEmpty()) {  // (Ctrl+R, or a caller that did not look at the button)
    message_->setText(read_only_);
    emit failed(read_only_);
    return;
  }
  SignInRequest sign;
  sign.action = auth::Action::kResolve;
  sign.title = tr("Re-solve (engineer)");
  sign.text = tr("Re-solve the base detection of %1 with %2; the new result is stored in the "
                 "session.")
                  .arg(QFileInfo(path_).fileName().toHtmlEscaped(), method_->currentText());
  QString refusal;
  const std::optional<SignedIn> s = AskSignIn(this, sign, sign_in_handler_, &refusal);
  if (!s) {
    engineer_->clear();
    message_->setText(refusal.isEmpty() ? tr("Not re-solved: it needs an engineer's sign-in.")
                                        : tr("Not re-solved: %1").arg(refusal));
    return;
  }
  // The verified user and role, never typed text.
  engineer_->setText(QString::fromStdString(auth::AuditName(s->user)));
  const session::ResolveRequest req = request();
  const std::string path = path_.toStdString();
  message_->setText(tr("Re-solving..."));
  running_ = true;
  watcher_.setFuture(QtConcurrent::run([path, req]() {
    ResolveJobResult out;
    auto r = session::ResolveBaseDetection(path, req);
    if (r)
      out.outcome = *r;
    else
      out.error = i18n::CoreText(r.error().message);
    return out;
  }));
  updateEnabled();
}

void ResolvePanel::finished() {
  running_ = false;
  const ResolveJobResult r = watcher_.result();
  updateEnabled();
  if (!r.error.isEmpty()) {
    message_->setText(tr("Not stored: %1").arg(r.error));
    emit failed(r.error);
    return;
  }
  QString text = tr("Stored result %1 (%2, %3)")
                     .arg(r.outcome.result_id)
                     .arg(QString::fromLatin1(BaseMethodName(r.outcome.summary.method)),
                          QString::fromLatin1(VerdictName(r.outcome.acceptance.verdict)));
  if (r.outcome.derived_from) text += tr("; result %1 is kept").arg(*r.outcome.derived_from);
  if (!r.outcome.migrated_from.empty())
    text += tr("; older file migrated to %1").arg(QString::fromStdString(r.outcome.session_path));
  message_->setText(text);
  emit resolved(QString::fromStdString(r.outcome.session_path), r.outcome.result_id);
}

QString ResolvePanel::message() const { return message_->text(); }

}  // namespace drillcal::ui
