#include "ui/wizard/motion_dialog.h"

#include "i18n/language.h"
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace drillcal::ui {

MotionDialog::MotionDialog(const MotionRequest& request, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("MotionDialog"));
  setWindowTitle(tr("Confirm robot motion"));
  auto* layout = new QVBoxLayout(this);
  auto* why = new QLabel(
      tr("<b>The robot is about to move:</b> %1<br>Velocity %2 mm/s, longest straight segment "
         "%3 mm. Keep clear of the robot and check the path is free.")
          .arg(request.why.toHtmlEscaped())
          .arg(request.velocity_mm_s, 0, 'f', 0)
          .arg(request.largest_step_mm, 0, 'f', 1),
      this);
  why->setWordWrap(true);
  layout->addWidget(why);
  auto* table = new QTableWidget(static_cast<int>(request.targets.size()) + 1, 6, this);
  table->setHorizontalHeaderLabels(
      {tr("X mm"), tr("Y mm"), tr("Z mm"), tr("A deg"), tr("B deg"), tr("C deg")});
  QStringList rows{tr("now")};
  auto fill = [&](int row, const XyzAbc& p) {
    const auto v = p.ToArray();
    for (int c = 0; c < 6; ++c) {
      const int decimals = c < 3 ? 2 : 3;
      const double shown = std::abs(v[c]) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v[c];
      auto* item = new QTableWidgetItem(QString::number(shown, 'f', decimals));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table->setItem(row, c, item);
    }
  };
  fill(0, request.start);
  for (size_t i = 0; i < request.targets.size(); ++i) {
    rows << tr("target %1").arg(i + 1);
    fill(static_cast<int>(i) + 1, request.targets[i]);
  }
  table->setVerticalHeaderLabels(rows);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->setMinimumWidth(640);
  table->resizeRowsToContents();
  int h = table->horizontalHeader()->sizeHint().height() + 2 * table->frameWidth();
  for (int r = 0; r < table->rowCount(); ++r) h += table->rowHeight(r);
  table->setFixedHeight(std::min(h, 420));
  layout->addWidget(table);
  if (request.virtual_cell) {
    rest_ =
        new QCheckBox(tr("VIRTUAL CELL: confirm every motion of this step automatically"), this);
    rest_->setObjectName(QStringLiteral("ConfirmRestOfStep"));
    rest_->setStyleSheet(QStringLiteral("color: #6a1b9a; font-weight: bold;"));
    layout->addWidget(rest_);
  }
  auto* buttons = new QDialogButtonBox(this);
  QPushButton* move = buttons->addButton(tr("&Move"), QDialogButtonBox::AcceptRole);
  move->setObjectName(QStringLiteral("MoveButton"));
  QPushButton* cancel = buttons->addButton(tr("&Cancel"), QDialogButtonBox::RejectRole);
  cancel->setObjectName(QStringLiteral("CancelButton"));
  cancel->setDefault(true);  // Enter never moves the robot by accident
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

MotionAnswer MotionDialog::answer() const {
  MotionAnswer a;
  a.move = result() == QDialog::Accepted;
  a.confirm_rest_of_step = a.move && rest_ != nullptr && rest_->isChecked();
  return a;
}

MotionAnswer MotionDialog::Ask(const MotionRequest& request, QWidget* parent) {
  MotionDialog d(request, parent);
  d.exec();
  return d.answer();
}

std::unique_ptr<QMessageBox> MakeOperatorBox(const workflow::OperatorRequest& request,
                                             bool virtual_cell, QWidget* parent) {
  auto box = std::make_unique<QMessageBox>(parent);
  box->setObjectName(QStringLiteral("OperatorDialog"));
  box->setWindowTitle(MotionDialog::tr("Manual action"));
  QString text = i18n::CoreText(request.instruction).toHtmlEscaped();
  if (virtual_cell)
    text += MotionDialog::tr(
        "<br><br><i>Virtual cell: OK places or removes the simulated gauge "
        "block.</i>");
  box->setText(text);
  box->setIcon(QMessageBox::Information);
  box->setStandardButtons(QMessageBox::Ok | QMessageBox::Cancel);
  box->setDefaultButton(QMessageBox::Ok);
  return box;
}

bool AskOperatorAction(const workflow::OperatorRequest& request, bool virtual_cell,
                       QWidget* parent) {
  auto box = MakeOperatorBox(request, virtual_cell, parent);
  return box->exec() == QMessageBox::Ok;
}

}  // namespace drillcal::ui
