#include "ui/wizard/position_page.h"

#include "ui/camera_view.h"
#include "ui/wizard/page_util.h"

#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace drillcal::ui {

PositionPage::PositionPage(QWidget* parent)
    : StepPage(WizardStep::kPosition,
               tr("Put the calibration plate in its fixture. Press Capture: the robot moves to "
                  "the taught plate pose (spindle over the plate's centre hole, pressure foot at "
                  "the safety height), the camera finds the plate holes P1..P5 and the pixel "
                  "scale and spindle position are computed."),
               tr("Capture plate image"), parent) {
  camera_ = new CameraView(this);
  camera_->setMinimumSize(360, 260);
  contentLayout()->addWidget(camera_, 3);
  auto* right = new QVBoxLayout;
  summary_ = MakeSummaryLabel(this);
  summary_->setText(tr("<i>Live camera image. No capture yet.</i>"));
  right->addWidget(summary_);
  holes_ = MakeTable({tr("Hole"), tr("u px"), tr("v px"), tr("fit residual px"), tr("residual mm"),
                      tr("sigma px")},
                     this);
  right->addWidget(holes_, 1);
  contentLayout()->addLayout(right, 2);
}

void PositionPage::showResult(const workflow::PositionStepResult& r) {
  camera_->showStill(
      StillFrame(r.capture.image, Overlays(r.capture.detection, r.identification.detection_index)));
  const auto& s = r.scale;
  const auto& p = r.position;
  summary_->setText(
      tr("<table cellpadding='3'>"
         "<tr><td><b>Pixel scale</b></td><td>%1 &plusmn; %2 px/mm</td></tr>"
         "<tr><td><b>Spindle position</b> (visual frame)</td><td>X %3 &nbsp;Y %4 mm &plusmn; %5 "
         "mm (image fit)</td></tr>"
         "<tr><td>Spindle by the paper's eq. 1</td><td>X %6 &nbsp;Y %7 mm</td></tr>"
         "<tr><td>Plate rotation in view</td><td>%8 deg</td></tr>"
         "<tr><td>Fit RMS</td><td>%9 mm (scale pairs %10 px)</td></tr>"
         "<tr><td>Holes identified</td><td>%11 of %12</td></tr>"
         "</table>")
          .arg(Num(s.px_per_mm, 4), Num(s.sigma_px_per_mm, 4))
          .arg(Num(p.spindle_in_visual_mm.x(), 4), Num(p.spindle_in_visual_mm.y(), 4),
               Num(p.sigma_spindle_mm, 4))
          .arg(Num(p.equation1_mm.x(), 4), Num(p.equation1_mm.y(), 4))
          .arg(Num(p.plate_rotation_deg, 3))
          .arg(Num(p.rms_mm, 4), Num(s.rms_px, 3))
          .arg(r.identification.holes.size())
          .arg(r.identification.holes.size() + r.identification.missing_ids.size()));
  std::vector<QStringList> rows;
  for (const auto& [id, px] : r.identification.holes) {
    QStringList row{QString::fromStdString(id), Num(px.x(), 3), Num(px.y(), 3)};
    auto res = r.identification.residuals_px.find(id);
    row << (res != r.identification.residuals_px.end() ? Num(res->second.norm(), 3)
                                                       : QStringLiteral("-"));
    auto mm = p.hole_residuals_mm.find(id);
    row << (mm != p.hole_residuals_mm.end() ? Num(mm->second.norm(), 4) : QStringLiteral("-"));
    auto idx = r.identification.detection_index.find(id);
    const bool have = idx != r.identification.detection_index.end() && idx->second >= 0 &&
                      idx->second < static_cast<int>(r.capture.detection.holes.size());
    row << (have ? Num(r.capture.detection.holes[idx->second].sigma_px, 4) : QStringLiteral("-"));
    rows.push_back(row);
  }
  for (const auto& id : r.identification.missing_ids)
    rows.push_back({QString::fromStdString(id), tr("not found"), "-", "-", "-", "-"});
  SetRows(holes_, rows);
  setAcceptance(r.acceptance);
}

QString PositionPage::summaryText() const { return summary_->text(); }

}  // namespace drillcal::ui
