#include "ui/wizard/test_devices_dialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace drillcal::ui {

TestDevicesDialog::TestDevicesDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("TestDevicesDialog"));
  setWindowTitle(tr("Test devices"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("Each device of the cell is read once, as at the start of a session. Nothing is moved "
         "or written."),
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("TestDevicesSummary"));
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 4, this);
  table_->setObjectName(QStringLiteral("TestDevicesTable"));
  table_->setHorizontalHeaderLabels({tr("Device"), tr("Check"), tr("Result"), tr("What to do")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(true);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
  table_->setMinimumSize(900, 300);
  resize(1180, 640);
  layout->addWidget(table_, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  again_ = buttons->addButton(tr("&Test again"), QDialogButtonBox::ActionRole);
  again_->setObjectName(QStringLiteral("TestAgainButton"));
  connect(again_, &QPushButton::clicked, this, [this] {
    setRunning();
    emit testRequested();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

void TestDevicesDialog::setRunning() {
  again_->setEnabled(false);
  summary_->setText(tr("Reading the devices..."));
}

void TestDevicesDialog::showReport(const DeviceTestReport& r) {
  again_->setEnabled(true);
  table_->setRowCount(0);
  if (!r.error.isEmpty() && r.checks.empty()) {
    summary_->setText(tr("<span style='color:#c62828'><b>The cell could not be connected:</b> "
                         "%1</span>")
                          .arg(r.error.toHtmlEscaped()));
    return;
  }
  int failed = 0, warnings = 0;
  table_->setRowCount(static_cast<int>(r.checks.size()));
  for (int i = 0; i < static_cast<int>(r.checks.size()); ++i) {
    const DeviceCheck& c = r.checks[i];
    if (!c.ok) (c.blocking ? failed : warnings) += 1;
    // The device is named on its first row only, so the table reads as one block per device.
    const bool first_of_device = i == 0 || r.checks[i - 1].label != c.label;
    const QString device =
        first_of_device ? QStringLiteral("%1\n%2").arg(DeviceKindName(c.kind), c.label) : QString();
    const QStringList cells{device, c.what, c.value, c.ok ? QString() : c.advice};
    for (int col = 0; col < 4; ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (!c.ok) item->setBackground(c.blocking ? QColor(255, 205, 210) : QColor(255, 236, 179));
      item->setToolTip(cells[col]);
      table_->setItem(i, col, item);
    }
  }
  table_->resizeRowsToContents();
  for (int i = 0; i < table_->rowCount(); ++i)  // show the first problem without scrolling
    if (!r.checks[i].ok) {
      table_->scrollToItem(table_->item(i, 0));
      break;
    }
  summary_->setText(failed > 0 ? tr("<span style='color:#c62828'><b>%1 check(s) failed</b>: a "
                                    "session cannot start until they pass.</span>")
                                     .arg(failed)
                    : warnings > 0
                        ? tr("<span style='color:#8a5a00'><b>All devices answered</b>; %1 "
                             "note(s) to look at before the robot moves.</span>")
                              .arg(warnings)
                        : tr("<span style='color:#2e7d32'><b>All devices answered as the cell "
                             "configuration expects.</b></span>"));
}

QString TestDevicesDialog::summary() const { return summary_->text(); }

}  // namespace drillcal::ui
