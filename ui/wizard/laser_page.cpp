#include "ui/wizard/laser_page.h"

#include "ui/laser_fit_plot.h"
#include "ui/wizard/page_util.h"

#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace drillcal::ui {

LaserPage::LaserPage(QWidget* parent)
    : StepPage(WizardStep::kLaser,
               tr("Press Measure and place each gauge block under the laser spot when asked "
                  "(remove it when asked). The readings against the block heights give the beam "
                  "angle; then the laser is zeroed at the safety height over the plate."),
               tr("Measure gauges and zero"), parent) {
  auto* left = new QVBoxLayout;
  live_ = new QLabel(tr("Laser: no reading yet"), this);
  live_->setObjectName(QStringLiteral("LaserLive"));
  QFont f = live_->font();
  f.setPointSizeF(f.pointSizeF() * 1.3);
  f.setBold(true);
  live_->setFont(f);
  left->addWidget(live_);
  table_ = MakeTable({tr("Gauge mm"), tr("Reading mm"), tr("Fit residual µm")}, this);
  table_->setMinimumHeight(160);
  table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  left->addWidget(table_);
  summary_ = MakeSummaryLabel(this);
  summary_->setText(tr("<i>No gauge series measured yet.</i>"));
  left->addWidget(summary_);
  left->addStretch(1);
  contentLayout()->addLayout(left, 2);
  plot_ = new LaserFitPlot(this);
  plot_->setMinimumSize(360, 300);
  contentLayout()->addWidget(plot_, 3);
}

void LaserPage::showReading(double mm) {
  ++readings_;
  live_->setText(tr("Laser: %1 mm (reading %2)").arg(Num(mm, 4)).arg(readings_));
}

void LaserPage::showResult(const LaserAndZeroResult& r) {
  const auto& l = r.laser;
  std::vector<QStringList> rows;
  for (size_t i = 0; i < l.heights_mm.size() && i < l.readings_mm.size(); ++i) {
    const QString res = i < l.summary.residuals_mm.size()
                            ? Num(l.summary.residuals_mm[i] * 1000.0, 2)
                            : QStringLiteral("-");
    rows.push_back({Num(l.heights_mm[i], 3), Num(l.readings_mm[i], 4), res});
  }
  SetRows(table_, rows);
  plot_->setData(l.heights_mm, l.readings_mm, l.summary);
  const auto& z = r.zero.summary;
  summary_->setText(
      tr("<table cellpadding='3'>"
         "<tr><td><b>Beam angle</b></td><td>%1 &plusmn; %2 deg</td></tr>"
         "<tr><td>Slope / intercept</td><td>%3 / %4 mm (reading sign %5)</td></tr>"
         "<tr><td>Fit RMS</td><td>%6 µm</td></tr>"
         "<tr><td><b>Laser zero s_z0</b></td><td>%7 &plusmn; %8 mm (%9 readings, one reading "
         "&sigma; %10 mm, at %11 mm)</td></tr></table>"
         "<p>Laser calibration: %12<br>Laser zero: %13</p>")
          .arg(Num(l.summary.beam_angle_deg, 4), Num(l.summary.sigma_beam_angle_deg, 4))
          .arg(Num(l.summary.slope, 5), Num(l.summary.intercept_mm, 4),
               Num(l.summary.reading_sign, 0))
          .arg(Num(l.summary.rms_mm * 1000.0, 2))
          .arg(Num(z.s_z0_mm, 4), Num(z.sigma_mean_mm, 4))
          .arg(z.count)
          .arg(Num(z.sigma_mm, 4), Num(z.safety_height_mm, 1))
          .arg(VerdictText(l.acceptance.verdict), VerdictText(r.zero.acceptance.verdict)));
  Acceptance a = l.acceptance;
  for (const auto& reason : r.zero.acceptance.reasons) a.reasons.push_back(reason);
  if (static_cast<int>(r.zero.acceptance.verdict) > static_cast<int>(a.verdict))
    a.verdict = r.zero.acceptance.verdict;
  setAcceptance(a);
}

QString LaserPage::summaryText() const { return summary_->text(); }

}  // namespace drillcal::ui
