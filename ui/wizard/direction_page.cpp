#include "ui/wizard/direction_page.h"

#include "ui/camera_view.h"
#include "ui/wizard/page_util.h"

#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace drillcal::ui {

DirectionPage::DirectionPage(QWidget* parent)
    : StepPage(WizardStep::kDirection,
               tr("Leave the plate where it is. Press Measure: the robot makes short moves along "
                  "its tool X and Y (and looks at the spindle hole) while the camera follows the "
                  "holes; their displacement gives the camera's angle to the tool frame."),
               tr("Measure moves"), parent) {
  camera_ = new CameraView(this);
  camera_->setMinimumSize(360, 260);
  contentLayout()->addWidget(camera_, 3);
  auto* right = new QVBoxLayout;
  summary_ = MakeSummaryLabel(this);
  summary_->setText(tr("<i>No moves measured yet.</i>"));
  right->addWidget(summary_);
  moves_ = MakeTable({tr("Move"), tr("robot dX mm"), tr("robot dY mm"), tr("Hole"),
                      tr("seen dX mm"), tr("seen dY mm"), tr("residual mm"), tr("length err mm")},
                     this);
  right->addWidget(moves_, 1);
  contentLayout()->addLayout(right, 3);
}

void DirectionPage::showResult(const workflow::DirectionStepResult& r) {
  const auto& s = r.summary;
  summary_->setText(
      tr("<table cellpadding='3'>"
         "<tr><td><b>Camera angle</b></td><td>%1 &plusmn; %2 deg</td></tr>"
         "<tr><td>Plate moves only (paper)</td><td>%3 &plusmn; %4 deg</td></tr>"
         "<tr><td>Scale check |seen| / |moved|</td><td>%5</td></tr>"
         "<tr><td>Residual RMS / worst length error</td><td>%6 mm / %7 mm</td></tr>"
         "<tr><td>Moves</td><td>%8%9</td></tr></table>")
          .arg(Num(s.camera_rotation_deg, 4), Num(s.sigma_rotation_deg, 4))
          .arg(Num(r.plate_only.camera_rotation_deg, 4), Num(r.plate_only.sigma_rotation_deg, 4))
          .arg(Num(s.scale_ratio, 5))
          .arg(Num(s.rms_mm, 4), Num(s.max_length_error_mm, 4))
          .arg(r.moves.size())
          .arg(r.sighting_used ? tr(" (including the spindle-hole sighting)") : QString()));
  std::vector<QStringList> rows;
  for (const auto& res : s.residuals) {
    QStringList row{QString::number(res.move_index + 1)};
    if (res.move_index >= 0 && res.move_index < static_cast<int>(r.moves.size())) {
      const auto& m = r.moves[res.move_index].move_in_tool_mm;
      row << Num(m.x(), 3) << Num(m.y(), 3);
    } else {
      row << "-"
          << "-";
    }
    row << QString::fromStdString(res.id) << Num(res.measured_mm.x(), 4)
        << Num(res.measured_mm.y(), 4) << Num(res.residual_mm.norm(), 4)
        << Num(res.length_error_mm, 4);
    rows.push_back(row);
  }
  SetRows(moves_, rows);
  setAcceptance(r.acceptance);
}

QString DirectionPage::summaryText() const { return summary_->text(); }

}  // namespace drillcal::ui
