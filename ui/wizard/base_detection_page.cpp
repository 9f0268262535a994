#include "ui/wizard/base_detection_page.h"

#include "core/codec/json_codec.h"
#include "core/session/session_reader.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/zones.h"
#include "ui/camera_view.h"
#include "ui/scene_view.h"
#include "ui/wizard/page_util.h"
#include "ui/wizard/worker_text.h"

#include "i18n/language.h"
#include <QButtonGroup>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace drillcal::ui {
namespace {

QString MethodTitle(BaseMethod m) {
  switch (m) {
    case BaseMethod::kDirect:
      return BaseDetectionPage::tr("Three-hole direct");
    case BaseMethod::kLeastSquares:
      return BaseDetectionPage::tr("Three-hole least squares");
    case BaseMethod::kTwoHole:
      return BaseDetectionPage::tr("Two-hole (P1 normal)");
  }
  return {};
}

// The method the operator chose, in the interface language (BaseChoiceName is the session's word).
QString ChoiceTitle(workflow::BaseChoice c) {
  return c == workflow::BaseChoice::kTwoHole ? BaseDetectionPage::tr("two-hole")
                                             : BaseDetectionPage::tr("three-hole");
}

QScrollArea* Scrolled(QLabel* label, QWidget* parent) {
  auto* area = new QScrollArea(parent);
  area->setWidget(label);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::StyledPanel);
  return area;
}

}  // namespace

QString BaseMethodHtml(const BaseOutcome& outcome, BaseMethod m) {
  const auto& r = outcome.result;
  QString html = QStringLiteral("<p style='margin:2px'><b>%1</b></p>").arg(MethodTitle(m));
  auto err = r.errors.find(m);
  auto it = r.frames.find(m);
  if (it == r.frames.end()) {
    html += BaseDetectionPage::tr("<p style='color:#c62828'>Could not run: %1</p>")
                .arg(err != r.errors.end() ? i18n::CoreText(err->second).toHtmlEscaped()
                                           : BaseDetectionPage::tr("no result"));
    return html;
  }
  const BaseDetectionSummary& s = it->second;
  auto acc = r.acceptance.find(m);
  if (acc != r.acceptance.end())
    html += QStringLiteral("<span style='color:%1; font-weight:bold'>%2</span>")
                .arg(VerdictColour(acc->second.verdict).name(),
                     VerdictText(acc->second.verdict).toUpper());
  const XyzAbc c = XyzAbcFromRigid(s.actual_from_nominal);
  html += BaseDetectionPage::tr(
              "<p><b>Correction C = actual_from_nominal</b> (robot base)<br>"
              "X %1 &nbsp;Y %2 &nbsp;Z %3 mm<br>A %4 &nbsp;B %5 &nbsp;C %6 deg</p>")
              .arg(Num(c.x, 4), Num(c.y, 4), Num(c.z, 4), Num(c.a, 5), Num(c.b, 5), Num(c.c, 5));
  if (s.covariance) {
    const auto& cov = *s.covariance;
    html += BaseDetectionPage::tr(
                "<p><b>Uncertainty (1 sigma)</b>: t %1 / %2 / %3 mm, r %4 / %5 / %6 deg</p>")
                .arg(Num(std::sqrt(cov(0, 0)), 4), Num(std::sqrt(cov(1, 1)), 4),
                     Num(std::sqrt(cov(2, 2)), 4), Num(std::sqrt(cov(3, 3)), 5),
                     Num(std::sqrt(cov(4, 4)), 5), Num(std::sqrt(cov(5, 5)), 5));
  }
  if (!s.target_errors.empty()) {
    double worst = 0, sum = 0, worst95 = 0;
    for (const auto& t : s.target_errors) {
      worst = std::max(worst, t.sigma_norm_mm);
      worst95 = std::max(worst95, t.radius95_mm);
      sum += t.sigma_norm_mm;
    }
    html += BaseDetectionPage::tr(
                "<p><b>Predicted error at the %1 program holes</b>: worst %2 mm rms radial "
                "(mean %3 mm); 95 % of the error within %4 mm</p>")
                .arg(s.target_errors.size())
                .arg(Num(worst, 4), Num(sum / s.target_errors.size(), 4), Num(worst95, 4));
  }
  if (s.residual_test) {
    const ResidualTest& t = *s.residual_test;
    html += BaseDetectionPage::tr(
                "<p>Residuals against the budget: chi&sup2; %1 on %2 dof, variance "
                "factor %3 (p = %4)</p>")
                .arg(Num(t.chi_square, 2))
                .arg(t.dof)
                .arg(Num(t.variance_factor, 2), Num(t.p_value, 3));
  }
  if (!s.budget.empty()) {
    // Lines, not a table: the three method panels share a 1280 px screen.
    html += BaseDetectionPage::tr(
        "<p><b>Uncertainty budget</b> at the worst program hole (share of the "
        "variance, u):");
    for (const auto& b : s.budget) {
      if (b.share < 0.005) continue;  // the full table is in the review and the CLI
      html += QStringLiteral("<br>%1 % %2%3 (%4 mm)")
                  .arg(Num(100 * b.share, 1), i18n::CoreText(b.input),
                       b.common ? BaseDetectionPage::tr(", all holes") : QString(),
                       Num(b.sigma_norm_mm, 3));
    }
    html += QStringLiteral("</p>");
  }
  html +=
      BaseDetectionPage::tr("<p>Fit RMS %1 mm, max %2 mm").arg(Num(s.rms_mm, 4), Num(s.max_mm, 4));
  if (!s.check_residuals.empty())
    html += BaseDetectionPage::tr("; check holes RMS %1, max %2 mm")
                .arg(Num(s.check_rms_mm, 4), Num(s.check_max_mm, 4));
  html += QStringLiteral("</p>");
  html += BaseDetectionPage::tr(
      "<table cellpadding='1' cellspacing='0' border='0'><tr><th align='left'>Hole</th><th>dX</th>"
      "<th>dY</th><th>dZ</th><th>|d| mm</th></tr>");
  auto row = [&](const HoleResidual& h, const QString& tag) {
    html += QStringLiteral(
                "<tr><td>%1%2</td><td align='right'>%3</td><td align='right'>%4</td>"
                "<td align='right'>%5</td><td align='right'><b>%6</b></td></tr>")
                .arg(QString::fromStdString(h.id), tag, Num(h.d_mm.x(), 4), Num(h.d_mm.y(), 4),
                     Num(h.d_mm.z(), 4), Num(h.norm_mm, 4));
  };
  for (const auto& h : s.residuals) row(h, QString());
  for (const auto& h : s.check_residuals) row(h, BaseDetectionPage::tr(" (check)"));
  html += QStringLiteral("</table>");
  if (!s.distances.empty()) {
    html += BaseDetectionPage::tr("<p><b>Hole distances</b> measured - nominal:<br>");
    QStringList parts;
    for (const auto& d : s.distances)
      parts << QStringLiteral("%1-%2 %3 mm")
                   .arg(QString::fromStdString(d.id_a), QString::fromStdString(d.id_b),
                        Num(d.diff_mm, 4));
    html += parts.join(QStringLiteral(", ")) + QStringLiteral("</p>");
  }
  for (const auto& w : s.warnings)
    html +=
        QStringLiteral("<p style='color:#8a5a00'>%1</p>").arg(i18n::CoreText(w).toHtmlEscaped());
  return html;
}

// The plan panel's text: what the core predicted (PredictBasePlanOptions), nothing computed here.
QString PlanHtml(const workflow::BasePlanOptions& o, int cell_repeats, double rp_mm) {
  const PlanPrediction& p = o.chosen;
  auto ids = [](const std::vector<std::string>& v) {
    QStringList l;
    for (const auto& id : v) l << QString::fromStdString(id);
    return l.isEmpty() ? BaseDetectionPage::tr("none") : l.join(QStringLiteral(", "));
  };
  auto within = [](const PlanPrediction& q) {
    return q.p_within ? BaseDetectionPage::tr("%1 %").arg(Num(100 * *q.p_within, 1))
                      : BaseDetectionPage::tr("at least %1 %").arg(Num(100 * q.p_within_low, 1));
  };
  const QString colour =
      VerdictColour(p.meets_tolerance ? Verdict::kGreen : Verdict::kAmber).name();
  QString html =
      BaseDetectionPage::tr(
          "<b>Plan</b> (predicted before measuring from the uncertainty budget, the head "
          "calibration and the declared robot RP %1 mm)<br>"
          "Fit holes: %2; check holes: %3; %4 capture(s) per hole, each from an "
          "independent approach (%5 captures)")
          .arg(Num(rp_mm, 3), ids(p.fit_ids), ids(p.check_ids))
          .arg(p.repeats)
          .arg(p.captures);
  if (p.repeats != cell_repeats)
    html += BaseDetectionPage::tr(
                " <i>(the step measures this many; the cell file's repeats_per_hole is %1)</i>")
                .arg(cell_repeats);
  html += QStringLiteral("<br><span style='color:%1; font-weight:bold'>").arg(colour);
  html += BaseDetectionPage::tr(
              "Predicted error at the %1 program holes: worst %2 mm rms radial, 99 % within %3 "
              "mm; all within the tolerance %4 mm: %5 (target %6 %) - %7")
              .arg(p.program.size())
              .arg(Num(p.worst_sigma_norm_mm, 4), Num(p.worst_radius99_mm, 4),
                   Num(p.tolerance_mm, 3), within(p), Num(100 * kPlanConfidence, 0),
                   p.meets_tolerance ? BaseDetectionPage::tr("meets the tolerance")
                                     : BaseDetectionPage::tr("does not meet the tolerance"));
  html += QStringLiteral("</span>");
  html += BaseDetectionPage::tr(
              "<br>Repeats reduce %1 % of that variance (robot repeatability, laser and "
              "detector noise); the calibration and the datum tolerance stay.")
              .arg(Num(100 * p.random_share, 0));
  if (o.one_more_repeat)
    html += BaseDetectionPage::tr(
                "<br>Option: %1 captures per hole: 99 % within %2 mm, all within "
                "tolerance %3")
                .arg(o.one_more_repeat->repeats)
                .arg(Num(o.one_more_repeat->worst_radius99_mm, 4), within(*o.one_more_repeat));
  for (const auto& m : o.more_holes)
    html += BaseDetectionPage::tr(
                "<br>Option: %1 as fit hole(s): 99 % within %2 mm, all within tolerance "
                "%3")
                .arg(ids(m.added), Num(m.prediction.worst_radius99_mm, 4), within(m.prediction));
  if (!p.meets_tolerance)
    html += o.repeats_to_meet > 0
                ? BaseDetectionPage::tr(
                      "<br>The holes shown meet the tolerance from %1 captures per hole.")
                      .arg(o.repeats_to_meet)
                : BaseDetectionPage::tr(
                      "<br>No number of captures up to %1 meets the tolerance with these "
                      "holes: the calibration's share dominates.")
                      .arg(workflow::kMaxRepeatsPerHole);
  return html;
}

BaseDetectionPage::BaseDetectionPage(QWidget* parent)
    : StepPage(WizardStep::kBase,
               tr("Choose the method, then press Measure: the camera is centred on each datum hole "
                  "in turn, the laser measures its height, and the compensation frame is fitted. "
                  "Three-hole shows the direct and the least-squares frame side by side."),
               tr("Measure datum holes"), parent) {
  auto* left = new QVBoxLayout;
  auto* choice = new QHBoxLayout;
  three_ = new QRadioButton(tr("Three-hole (direct + least squares)"), this);
  three_->setObjectName(QStringLiteral("ThreeHole"));
  two_ = new QRadioButton(tr("Two-hole"), this);
  two_->setObjectName(QStringLiteral("TwoHole"));
  three_->setChecked(true);
  auto* group = new QButtonGroup(this);
  group->addButton(three_);
  group->addButton(two_);
  // Another method than the one shown: the results below do not answer it (Next waits for a
  // run of that method, or for the choice to be undone).
  connect(group, &QButtonGroup::buttonToggled, this, [this](QAbstractButton*, bool on) {
    if (!on || !outcome_) return;
    if (this->choice() == outcome_->choice) {
      setStale(QString());
      return;
    }
    setStale(tr("The results shown are of the %1 run %2; press Measure for a %3 run, or "
                "choose %1 again.")
                 .arg(ChoiceTitle(outcome_->choice))
                 .arg(outcome_->run)
                 .arg(ChoiceTitle(this->choice())));
  });
  choice->addWidget(three_);
  choice->addWidget(two_);
  choice->addStretch(1);
  left->addLayout(choice);
  auto* plan_row = new QHBoxLayout;
  plan_row->addWidget(new QLabel(tr("Plan: captures per hole"), this));
  plan_watcher_ = new QFutureWatcher<PlanPrediction>(this);
  connect(plan_watcher_, &QFutureWatcherBase::finished, this, &BaseDetectionPage::planPredicted);
  plan_repeats_ = new QSpinBox(this);
  plan_repeats_->setObjectName(QStringLiteral("PlanRepeats"));
  plan_repeats_->setRange(1, workflow::kMaxRepeatsPerHole);
  plan_repeats_->setToolTip(
      tr("Captures per datum hole, each from an independent approach: the plan shows the "
         "predicted error for it and the step measures with it (a value other than the cell "
         "file's repeats_per_hole is written to the audit log)."));
  plan_row->addWidget(plan_repeats_);
  plan_row->addStretch(1);
  connect(plan_repeats_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { updatePlan(); });
  connect(group, &QButtonGroup::buttonToggled, this, [this](QAbstractButton*, bool on) {
    if (on) updatePlan();
  });
  camera_ = new CameraView(this);
  camera_->setMinimumSize(300, 150);
  left->addWidget(camera_, 3);
  progress_ = new QLabel(tr("No datum hole measured yet."), this);
  progress_->setObjectName(QStringLiteral("BaseProgress"));
  progress_->setWordWrap(true);
  left->addWidget(progress_);
  holes_ = MakeTable({tr("Hole"), tr("state"), tr("residual mm"), tr("|d|/sigma"),
                      tr("3 sigma used"), tr("X mm"), tr("Y mm"), tr("Z mm"), tr("laser mm")},
                     this);
  holes_->setObjectName(QStringLiteral("DatumHoleTable"));
  holes_->setSelectionBehavior(QAbstractItemView::SelectRows);
  holes_->setSelectionMode(QAbstractItemView::SingleSelection);
  holes_->setToolTip(
      tr("Datum holes, most suspect first: the residual against the frame over what the "
         "uncertainty budget predicts for it. Beyond 100 % of its 3-sigma envelope a hole is "
         "flagged; select it to re-measure or exclude it."));
  // Header and at least three rows at any window size (1280x800 included), at most about six.
  const int row_h = holes_->verticalHeader()->defaultSectionSize();
  const int head_h = holes_->horizontalHeader()->sizeHint().height() + 2 * holes_->frameWidth();
  holes_->setMinimumHeight(head_h + 3 * row_h + holes_->horizontalScrollBar()->sizeHint().height());
  holes_->setMaximumHeight(head_h + 6 * row_h + holes_->horizontalScrollBar()->sizeHint().height());
  left->addWidget(holes_, 1);
  auto* edits = new QHBoxLayout;
  remeasure_ = new QPushButton(tr("Re-measure hole..."), this);
  remeasure_->setObjectName(QStringLiteral("RemeasureHole"));
  remeasure_->setToolTip(
      tr("The robot drives back to the selected datum hole and measures it "
         "again; the frames are re-solved. The old observation stays stored."));
  exclude_ = new QPushButton(tr("Exclude from fit..."), this);
  exclude_->setObjectName(QStringLiteral("ExcludeHole"));
  exclude_->setToolTip(
      tr("Leaves the selected fit hole out of every frame and re-solves; "
         "reversible (Include in fit)."));
  edits->addWidget(remeasure_);
  edits->addWidget(exclude_);
  edits->addStretch(1);
  left->addLayout(edits);
  head_override_ = new QPushButton(tr("Engineer override of the head check..."), this);
  head_override_->setObjectName(QStringLiteral("HeadCheckOverride"));
  head_override_->setToolTip(
      tr("A head check found the measuring head drifted since its calibration. Recalibrate "
         "(steps 1-3); or an engineer lets base detection run with this head, with a reason "
         "(both are written to the audit log)."));
  head_override_->setVisible(false);
  connect(head_override_, &QPushButton::clicked, this,
          &BaseDetectionPage::requestHeadCheckOverride);
  left->addWidget(head_override_);
  connect(remeasure_, &QPushButton::clicked, this,
          [this] { requestEdit(HoleEdit::Kind::kRemeasure); });
  connect(exclude_, &QPushButton::clicked, this, [this] {
    const QString id = selectedHole();
    const bool excluded = outcome_ && outcome_->result.excluded.count(id.toStdString()) > 0;
    requestEdit(excluded ? HoleEdit::Kind::kInclude : HoleEdit::Kind::kExclude);
  });
  connect(holes_, &QTableWidget::itemSelectionChanged, this, [this] { updateEditButtons(); });
  updateEditButtons();
  contentLayout()->addLayout(left, 4);  // (4:6: the method panels fit side by side at 1280 px)

  auto* right = new QVBoxLayout;
  right->addLayout(plan_row);
  zone_table_ = MakeTable({tr("Zone"), tr("Base"), tr("Datum holes"), tr("Verdict"), tr("Measured"),
                           tr("Predicted error")},
                          this);
  zone_table_->setObjectName(QStringLiteral("ZoneOverview"));
  zone_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  zone_table_->setSelectionMode(QAbstractItemView::SingleSelection);
  zone_table_->setToolTip(
      tr("Every compensation zone of the part: each has its own datum holes, its own frame and "
         "base. Click a measured zone to show its frame below."));
  zone_table_->hide();
  connect(zone_table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (const QTableWidgetItem* item = zone_table_->item(row, 0)) showZone(item->text());
  });
  right->addWidget(zone_table_);
  auto* panels = new QHBoxLayout;
  left_panel_ = MakeSummaryLabel(this);
  left_panel_->setObjectName(QStringLiteral("MethodPanelLeft"));
  right_panel_ = MakeSummaryLabel(this);
  right_panel_->setObjectName(QStringLiteral("MethodPanelRight"));
  // Before measuring, the left panel shows the plan (updatePlan).
  plan_html_ = tr("<i>Plan: known once steps 1-3 are done.</i>");
  left_panel_->setText(tr("<i>No frame yet.</i><p>%1</p>").arg(plan_html_));
  panels->addWidget(Scrolled(left_panel_, this), 1);
  panels->addWidget(Scrolled(right_panel_, this), 1);
  right->addLayout(panels, 4);
  comparison_ = MakeSummaryLabel(this);
  comparison_->setObjectName(QStringLiteral("RunComparison"));
  comparison_->hide();
  right->addWidget(comparison_);
  truth_ = MakeSummaryLabel(this);
  truth_->setObjectName(QStringLiteral("TruthComparison"));
  right->addWidget(truth_);
  scene_ = new SceneView(this);
  scene_->setMinimumHeight(150);
  right->addWidget(scene_, 3);
  contentLayout()->addLayout(right, 6);
}

BaseChoice BaseDetectionPage::choice() const {
  return two_->isChecked() ? BaseChoice::kTwoHole : BaseChoice::kThreeHole;
}

void BaseDetectionPage::setChoice(BaseChoice c) {
  (c == BaseChoice::kTwoHole ? two_ : three_)->setChecked(true);
}

BaseMethod BaseDetectionPage::primaryMethod() const {
  return workflow::PrimaryMethod(outcome_ ? outcome_->choice : choice());
}

void BaseDetectionPage::showProgress(const QString& text) { progress_->setText(text); }

void BaseDetectionPage::showReading(double mm) {
  last_laser_mm_ = mm;
  const QString reading = tr(" | laser %1 mm");  // the previous reading goes
  progress_->setText(progress_->text().section(reading.section(QStringLiteral("%1"), 0, 0), 0, 0) +
                     reading.arg(Num(mm, 4)));
}

QString BaseDetectionPage::methodText(BaseMethod m) const {
  if (!outcome_) return {};
  return BaseMethodHtml(*outcome_, m);
}

QString BaseDetectionPage::selectedHole() const {
  const auto rows = holes_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return {};
  const QTableWidgetItem* item = holes_->item(rows.front().row(), 0);
  return item ? item->data(Qt::UserRole).toString() : QString();
}

bool BaseDetectionPage::selectHole(const QString& id) {
  for (int r = 0; r < holes_->rowCount(); ++r) {
    if (holes_->item(r, 0) && holes_->item(r, 0)->data(Qt::UserRole).toString() == id) {
      holes_->selectRow(r);
      return true;
    }
  }
  return false;
}

QString BaseDetectionPage::comparisonText() const { return comparison_->text(); }

void BaseDetectionPage::setPlanInputs(const workflow::CellConfig& cfg,
                                      const HeadCalibration& head) {
  // Every snapshot brings the inputs again: predict only when they changed (the prediction draws
  // 20 000 samples per option, in a background thread).
  if (plan_cfg_ && plan_head_ &&
      workflow::CellConfigToJson(*plan_cfg_) == workflow::CellConfigToJson(cfg) &&
      codec::ToJson(*plan_head_) == codec::ToJson(head))
    return;
  const bool first = !plan_cfg_;
  plan_cfg_ = cfg;
  plan_head_ = head;
  if (first) {
    const QSignalBlocker block(plan_repeats_);
    plan_repeats_->setValue(cfg.repeats_per_hole);
  }
  updatePlan();
}

bool BaseDetectionPage::loadPlanFromSession(const QString& path) {
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return false;
  auto restored = workflow::RestoreSession(**reader);
  if (!restored || !restored->cell_config || !restored->head) return false;
  setPlanInputs(*restored->cell_config, *restored->head);
  return true;
}

QString BaseDetectionPage::planText() const { return plan_html_; }

void BaseDetectionPage::updatePlan() {
  if (!plan_cfg_ || !plan_head_) return;
  if (plan_watcher_->isRunning()) {  // predicted again with the newest inputs when it is done
    plan_again_ = true;
    return;
  }
  plan_again_ = false;
  const workflow::CellConfig cfg = *plan_cfg_;
  const HeadCalibration head = *plan_head_;
  const int repeats = plan_repeats_->value();
  const BaseMethod method = workflow::PrimaryMethod(choice());
  plan_watcher_->setFuture(QtConcurrent::run([cfg, head, repeats, method] {
    PlanPrediction p;
    p.file_repeats = cfg.repeats_per_hole;
    p.robot_repeatability_mm = cfg.RobotRepeatabilityMm();
    auto o = workflow::PredictBasePlanOptions(cfg, head, repeats, method);
    if (o)
      p.options = std::move(*o);
    else
      p.error = i18n::CoreText(o.error().message);
    return p;
  }));
}

void BaseDetectionPage::planPredicted() {
  if (plan_again_) {  // the inputs changed meanwhile: this prediction is already out of date
    updatePlan();
    return;
  }
  const PlanPrediction p = plan_watcher_->result();
  plan_html_ = p.options ? PlanHtml(*p.options, p.file_repeats, p.robot_repeatability_mm)
                         : tr("<i>Plan: %1</i>").arg(p.error.toHtmlEscaped());
  if (!outcome_) left_panel_->setText(tr("<i>No frame yet.</i><p>%1</p>").arg(plan_html_));
}

bool BaseDetectionPage::waitForPlan(int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (plan_watcher_->isRunning() || plan_again_) {
    if (t.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  QCoreApplication::processEvents();  // the finished signal of the last one
  return !plan_watcher_->isRunning() && !plan_again_;
}

void BaseDetectionPage::updateEditButtons() {
  const QString id = selectedHole();
  const bool can = outcome_.has_value() && !id.isEmpty();
  remeasure_->setEnabled(can);
  exclude_->setEnabled(can);
  const bool excluded = can && outcome_->result.excluded.count(id.toStdString()) > 0;
  exclude_->setText(excluded ? tr("Include in fit...") : tr("Exclude from fit..."));
}

std::optional<QString> BaseDetectionPage::askText(const QString& title, const QString& prompt) {
  if (ask_reason_) return ask_reason_(title, prompt);
  bool ok = false;
  const QString text =
      QInputDialog::getText(this, title, prompt, QLineEdit::Normal, QString(), &ok);
  if (!ok) return std::nullopt;
  return text;
}

void BaseDetectionPage::showHeadCheckRefusal(const QString& reason) {
  head_override_->setVisible(true);
  head_override_->setToolTip(reason);
}

void BaseDetectionPage::requestHeadCheckOverride() {
  SignInRequest r;
  r.action = auth::Action::kOverrideHeadCheck;
  r.title = tr("Engineer override of the head check");
  r.text = tr("The head check refused base detection: %1<p>Why may base detection run with this "
              "head?")
               .arg(head_override_->toolTip().toHtmlEscaped());
  r.needs_reason = true;
  QString refusal;
  const std::optional<SignedIn> s =
      sign_in_ ? sign_in_(r, &refusal) : AskSignIn(this, r, {}, &refusal);
  if (!s) {
    showError(refusal.isEmpty() ? tr("No override: it needs an engineer's sign-in and a reason.")
                                : tr("No override: %1").arg(refusal));
    return;
  }
  // The verified user and role, never typed text.
  const QString who = QString::fromStdString(auth::AuditName(s->user));
  head_override_->setVisible(false);
  emit headCheckOverrideRequested(who, s->reason);
  showNote(tr("Override by %1 recorded for this session: press Measure to run base detection.")
               .arg(who));
}

void BaseDetectionPage::requestEdit(HoleEdit::Kind kind) {
  const QString id = selectedHole();
  if (!outcome_ || id.isEmpty()) return;
  HoleEdit edit;
  edit.kind = kind;
  edit.run = outcome_->run;
  edit.hole = id;
  if (kind == HoleEdit::Kind::kRemeasure) {
    // The operator's: a new observation supersedes the old one, nothing is lost.
    const std::optional<QString> why =
        askText(tr("Re-measure %1").arg(id),
                tr("Why? The reason is stored in the session's audit log with your name."));
    if (!why) return;
    if (why->trimmed().isEmpty()) {
      showError(tr("Nothing was changed: say why %1 is %2.").arg(id, tr("re-measured")));
      return;
    }
    edit.why = why->trimmed();
    emit holeEditRequested(edit);
    return;
  }
  // Leaving a datum hole out of the fit, or taking it in again, changes the compensation frame:
  // an engineer signs it with a reason (docs/ROLES.md); the verified name goes into the audit log.
  const bool exclude = kind == HoleEdit::Kind::kExclude;
  SignInRequest r;
  r.action = auth::Action::kResolve;
  r.title = exclude ? tr("Exclude %1 from the fit (engineer)").arg(id)
                    : tr("Include %1 in the fit (engineer)").arg(id);
  r.text = exclude ? tr("Leaving %1 out of the fit changes the compensation frame: an engineer "
                        "signs it.<p>Why is %1 excluded?")
                         .arg(id.toHtmlEscaped())
                   : tr("Taking %1 into the fit again changes the compensation frame: an "
                        "engineer signs it.<p>Why is %1 included again?")
                         .arg(id.toHtmlEscaped());
  r.needs_reason = true;
  QString refusal;
  const std::optional<SignedIn> s =
      sign_in_ ? sign_in_(r, &refusal) : AskSignIn(this, r, {}, &refusal);
  if (!s) {
    showError(refusal.isEmpty()
                  ? tr("Nothing was changed: %1 is %2 only with an engineer's sign-in and a "
                       "reason.")
                        .arg(id, exclude ? tr("excluded") : tr("included again"))
                  : tr("Nothing was changed: %1").arg(refusal));
    return;
  }
  edit.why = s->reason;
  edit.by = QString::fromStdString(auth::AuditName(s->user));  // the verified user
  emit holeEditRequested(edit);
}

bool BaseDetectionPage::showZone(const QString& name) {
  const auto it = zone_runs_.find(name);
  if (it == zone_runs_.end()) return false;
  const BaseOutcome o = it->second;  // showResult replaces the map's entry
  showResult(o);
  return true;
}

void BaseDetectionPage::showZoneOverview(const BaseOutcome& o) {
  zone_table_->setVisible(!o.zones.empty());
  if (o.zones.empty()) return;
  if (!o.zone.isEmpty()) zone_runs_[o.zone] = o;
  std::vector<QStringList> rows;
  for (const ZoneOutcome& z : o.zones) {
    QString predicted = tr("-");
    if (z.worst_sigma_mm && z.worst_radius95_mm)
      predicted = tr("%1 mm rms, 95 % within %2 mm")
                      .arg(Num(*z.worst_sigma_mm, 4), Num(*z.worst_radius95_mm, 4));
    rows.push_back({z.name, QStringLiteral("BASE_DATA[%1]").arg(z.base_index),
                    z.datum_ids.join(QStringLiteral(", ")),
                    z.verdict ? VerdictText(z.verdict->verdict).toUpper() : tr("-"),
                    z.measured_now ? tr("run %1").arg(z.run) : tr("not yet"), predicted});
  }
  SetRows(zone_table_, rows);
  zone_table_->clearSelection();
  for (int i = 0; i < zone_table_->rowCount() && i < static_cast<int>(o.zones.size()); ++i) {
    const ZoneOutcome& z = o.zones[i];
    if (z.verdict && zone_table_->item(i, 3))
      zone_table_->item(i, 3)->setForeground(VerdictColour(z.verdict->verdict));
    for (int c = 0; c < zone_table_->columnCount(); ++c) {
      QTableWidgetItem* item = zone_table_->item(i, c);
      if (item == nullptr) continue;
      if (z.current) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
        item->setSelected(true);  // the zone whose run is shown below
      }
      QString tip =
          tr("Predicted error of the zone's frame at its %1 program holes: the worst hole's rms "
             "radial error and the radius holding 95 % of its error.")
              .arg(z.program_holes);
      if (z.verdict && !z.verdict->reasons.empty())
        tip += QStringLiteral("\n") + i18n::CoreText(z.verdict->reasons.front());
      item->setToolTip(tip);
    }
  }
  const int row_h = zone_table_->verticalHeader()->defaultSectionSize();
  const int head_h =
      zone_table_->horizontalHeader()->sizeHint().height() + 2 * zone_table_->frameWidth();
  zone_table_->setFixedHeight(head_h + zone_table_->rowCount() * row_h +
                              zone_table_->horizontalScrollBar()->sizeHint().height());
}

void BaseDetectionPage::showResult(const BaseOutcome& o) {
  outcome_ = o;
  showZoneOverview(o);
  setChoice(o.choice);
  const auto& r = o.result;
  // One row per reviewed hole (most suspect first), with its measurement.
  struct Row {
    const workflow::HoleReview* review;
    const workflow::DatumMeasurement* hole;
  };
  std::vector<Row> shown;
  for (const auto& v : o.review) {
    auto m = std::find_if(r.holes.begin(), r.holes.end(),
                          [&](const workflow::DatumMeasurement& d) { return d.id == v.id; });
    if (m != r.holes.end()) shown.push_back({&v, &*m});
  }
  std::vector<QStringList> rows;
  for (const Row& row : shown) {
    const workflow::HoleReview& v = *row.review;
    const workflow::DatumMeasurement& m = *row.hole;
    QString state = v.excluded ? tr("excluded") : v.flagged ? tr("OUTLIER?") : tr("in fit");
    if (v.role == HoleRole::kCheck) state = v.flagged ? tr("check, OUTLIER?") : tr("check");
    if (v.remeasured) state += tr(", re-measured");
    const bool judged = v.has_residual && v.normalised > 0;
    rows.push_back(
        {QString::fromStdString(v.id), state,
         v.has_residual ? Num(v.residual_mm, 4) : QStringLiteral("-"),
         judged ? Num(v.normalised, 2) : QStringLiteral("-"),
         judged ? QStringLiteral("%1 %").arg(Num(100 * v.envelope_share, 0)) : QStringLiteral("-"),
         Num(m.p_base.x(), 3), Num(m.p_base.y(), 3), Num(m.p_base.z(), 3),
         Num(m.observation.laser_mm, 4)});
  }
  SetRows(holes_, rows);
  for (int i = 0; i < holes_->rowCount() && i < static_cast<int>(shown.size()); ++i) {
    const workflow::HoleReview& v = *shown[i].review;
    QString tip = tr("measurement %1; search %2 images, %3 centring moves")
                      .arg(v.measurement_id)
                      .arg(shown[i].hole->search_positions)
                      .arg(shown[i].hole->centring_moves);
    if (v.excluded) tip += tr("\nexcluded: %1").arg(QString::fromStdString(v.exclusion_reason));
    if (v.flagged) tip += tr("\nflagged: %1").arg(i18n::CoreText(v.reason));
    for (int c = 0; c < holes_->columnCount(); ++c) {
      QTableWidgetItem* item = holes_->item(i, c);
      if (!item) continue;
      item->setToolTip(tip);
      if (v.flagged && !v.excluded) item->setBackground(QColor(0xff, 0xe0, 0xb2));
      if (v.excluded) item->setForeground(QColor(0x75, 0x75, 0x75));
    }
    if (holes_->item(i, 0)) holes_->item(i, 0)->setData(Qt::UserRole, QString::fromStdString(v.id));
  }
  updateEditButtons();
  // The newest image of the run: the last hole measured (a re-measured one after a re-measure).
  auto newest = std::max_element(
      r.holes.begin(), r.holes.end(),
      [](const workflow::DatumMeasurement& a, const workflow::DatumMeasurement& b) {
        return a.measurement_id < b.measurement_id;
      });
  if (newest != r.holes.end() && newest->measurement_id == 0) newest = std::prev(r.holes.end());
  if (newest != r.holes.end() && !newest->image.empty()) {
    HoleOverlay ov;
    const DetectedHole& d = newest->detected;
    ov.centre_px = QPointF(d.centre_px.x(), d.centre_px.y());
    ov.semi_axes_px = QSizeF(d.semi_major_px, d.semi_minor_px);
    ov.angle_deg = d.angle_deg;
    ov.id = QString::fromStdString(newest->id);
    camera_->showStill(StillFrame(newest->image, {ov}));
  }
  progress_->setText((o.zone.isEmpty()
                          ? QString()
                          : tr("Zone %1, BASE_DATA[%2]: ").arg(o.zone).arg(o.base_index)) +
                     tr("Run %1 (%2): %3 datum holes measured, stored %4.")
                         .arg(o.run)
                         .arg(ChoiceTitle(o.choice))
                         .arg(r.holes.size())
                         .arg(o.stored_utc));
  comparison_->setVisible(o.before.has_value());
  if (o.before) {
    // A re-solve: the frame before and after the change side by side (the primary method).
    BaseOutcome before = o;
    before.result = *o.before;
    before.run = o.before_run;
    const BaseMethod m = primaryMethod();
    left_panel_->setText(tr("<p><b>Before: run %1</b></p>").arg(o.before_run) +
                         BaseMethodHtml(before, m));
    right_panel_->setText(tr("<p><b>After: run %1</b> (%2)</p>")
                              .arg(o.run)
                              .arg(i18n::CoreText(o.change).toHtmlEscaped()) +
                          BaseMethodHtml(o, m));
    comparison_->setText(o.comparison.toHtmlEscaped());
  } else if (o.choice == BaseChoice::kThreeHole) {
    left_panel_->setText(BaseMethodHtml(o, BaseMethod::kDirect));
    right_panel_->setText(BaseMethodHtml(o, BaseMethod::kLeastSquares));
  } else {
    left_panel_->setText(BaseMethodHtml(o, BaseMethod::kTwoHole));
    right_panel_->setText(
        tr("<i>The two-hole method uses P1, P2 and the surface normal measured "
           "at P1; choose three-hole to compare the direct and least-squares "
           "frames.</i>"));
  }
  // The virtual cell knows the truth: show how far each frame is from it.
  truth_->clear();
  if (!o.truth_report_json.isEmpty()) {
    const auto j = nlohmann::json::parse(o.truth_report_json.toStdString(), nullptr, false);
    if (!j.is_discarded() && j.contains("frames")) {
      QStringList parts;
      for (const auto& [name, f] : j["frames"].items()) {
        if (!f.contains("max_error_mm")) continue;
        QString title = QString::fromStdString(name);  // the report names a frame by its method
        if (name == BaseMethodName(BaseMethod::kDirect)) title = tr("direct");
        if (name == BaseMethodName(BaseMethod::kLeastSquares)) title = tr("least squares");
        if (name == BaseMethodName(BaseMethod::kTwoHole))
          title = ChoiceTitle(workflow::BaseChoice::kTwoHole);
        parts << QStringLiteral("%1 %2 mm").arg(title, Num(f["max_error_mm"].get<double>(), 4));
      }
      truth_->setText(tr("<span style='color:#6a1b9a'><b>Virtual cell truth:</b> largest error "
                         "at the datum holes: %1</span>")
                          .arg(parts.join(QStringLiteral(", "))));
    }
  }
  SceneContent scene;
  scene.nominal = o.nominal_holes;
  scene.measured = workflow::MeasuredHoles(r.holes, o.nominal_holes);
  auto it = r.frames.find(primaryMethod());
  if (it != r.frames.end()) scene.detection = it->second;
  scene.base_from_workpiece_nominal = o.base_from_workpiece_nominal;
  // A zoned part: the other zones' holes beside this zone's, each zone's outline and base.
  for (const ZoneOutcome& z : o.zones) {
    if (!z.measured_now) continue;  // nothing measured to draw yet
    std::vector<Eigen::Vector3d> corners;
    for (const Hole& m : z.measured) corners.push_back(m.p_mm);
    scene.zones.push_back({z.name, z.base_index, workflow::ZoneOutline(corners), z.current});
    if (z.current) continue;
    scene.nominal.insert(scene.nominal.end(), z.nominal.begin(), z.nominal.end());
    scene.measured.insert(scene.measured.end(), z.measured.begin(), z.measured.end());
  }
  scene_->setContent(scene);
  auto acc = r.acceptance.find(primaryMethod());
  if (acc != r.acceptance.end()) {
    setAcceptance(acc->second);
  } else {
    Acceptance a;
    auto e = r.errors.find(primaryMethod());
    a.Raise(Verdict::kRed, e != r.errors.end() ? e->second : std::string(worker_text::kNoFrame));
    setAcceptance(a);
  }
}

}  // namespace drillcal::ui
