#include "ui/wizard/write_confirm_dialog.h"

#include "ui/number_text.h"
#include "ui/wizard/step_page.h"

#include "i18n/language.h"
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace drillcal::ui {

WriteConfirmDialog::WriteConfirmDialog(const robot_export::WritePreview& p, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("WriteConfirmDialog"));
  setWindowTitle(tr("Confirm robot write"));
  auto* layout = new QVBoxLayout(this);
  const QString base = QStringLiteral("BASE_DATA[%1]").arg(p.base_index);
  auto* what = new QLabel(
      tr("<b>%1 on %2 is about to be changed.</b> The robot program will use the new base at "
         "its next motion in this base. Name: %3.<br>Frame: %4")
          .arg(base, i18n::CoreText(p.target).toHtmlEscaped(),
               QString::fromStdString(p.name).toHtmlEscaped(),
               i18n::CoreText(p.frame_description).toHtmlEscaped()),
      this);
  what->setObjectName(QStringLiteral("WriteWhat"));
  what->setWordWrap(true);
  layout->addWidget(what);
  auto* table = new QTableWidget(2, 6, this);
  table->setObjectName(QStringLiteral("WriteValues"));
  table->setHorizontalHeaderLabels(
      {tr("X mm"), tr("Y mm"), tr("Z mm"), tr("A deg"), tr("B deg"), tr("C deg")});
  table->setVerticalHeaderLabels({tr("now (read back)"), tr("new")});
  auto fill = [&](int row, const XyzAbc& f) {
    const auto v = f.ToArray();
    for (int c = 0; c < 6; ++c) {
      auto* item = new QTableWidgetItem(Num(v[c], c < 3 ? 4 : 5));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table->setItem(row, c, item);
    }
  };
  fill(0, p.current);
  fill(1, p.replacement);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->setMinimumWidth(720);
  table->resizeRowsToContents();
  int h = table->horizontalHeader()->sizeHint().height() + 2 * table->frameWidth();
  for (int r = 0; r < table->rowCount(); ++r) h += table->rowHeight(r);
  table->setFixedHeight(h);
  layout->addWidget(table);
  auto* change =
      new QLabel(tr("Change: %1 mm, %2 deg.")
                     .arg(Num(p.change.translation_mm, 3), Num(p.change.rotation_deg, 4)),
                 this);
  change->setObjectName(QStringLiteral("WriteChange"));
  layout->addWidget(change);
  auto* verdict = new QLabel(tr("<b>Verdict of this frame:</b> ") + VerdictHtml(p.verdict), this);
  verdict->setObjectName(QStringLiteral("WriteVerdict"));
  verdict->setWordWrap(true);
  verdict->setTextFormat(Qt::RichText);
  layout->addWidget(verdict);
  auto* buttons = new QDialogButtonBox(this);
  QPushButton* write = buttons->addButton(tr("&Write %1").arg(base), QDialogButtonBox::AcceptRole);
  write->setObjectName(QStringLiteral("WriteButton"));
  write->setAutoDefault(false);
  QPushButton* cancel = buttons->addButton(tr("&Cancel"), QDialogButtonBox::RejectRole);
  cancel->setObjectName(QStringLiteral("CancelButton"));
  cancel->setDefault(true);  // Enter never changes the robot by accident
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

bool WriteConfirmDialog::Ask(const robot_export::WritePreview& preview, QWidget* parent) {
  WriteConfirmDialog d(preview, parent);
  return d.exec() == QDialog::Accepted;
}

}  // namespace drillcal::ui
