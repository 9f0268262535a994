#include "ui/device_status_bar.h"

#include <QHBoxLayout>
#include <QLabel>

namespace drillcal::ui {
namespace {

QString StateColour(DeviceState s) {
  switch (s) {
    case DeviceState::kConnected:
      return QStringLiteral("#2e9e44");
    case DeviceState::kConnecting:
      return QStringLiteral("#d99a00");
    case DeviceState::kError:
      return QStringLiteral("#c62828");
    case DeviceState::kNotConnected:
      break;
  }
  return QStringLiteral("#808080");
}

}  // namespace

QString DeviceKindName(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::kRobot:
      return QObject::tr("Robot");
    case DeviceKind::kCamera:
      return QObject::tr("Camera");
    case DeviceKind::kLaser:
      return QObject::tr("Laser");
  }
  return {};
}

QString DeviceStateName(DeviceState state) {
  switch (state) {
    case DeviceState::kNotConnected:
      return QObject::tr("not connected");
    case DeviceState::kConnecting:
      return QObject::tr("connecting");
    case DeviceState::kConnected:
      return QObject::tr("connected");
    case DeviceState::kError:
      return QObject::tr("error");
  }
  return {};
}

DeviceStatusBar::DeviceStatusBar(QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("DeviceStatusBar"));
  setFrameShape(QFrame::StyledPanel);
  setStyleSheet(
      QStringLiteral("#DeviceStatusBar { background: #f1f3f5; border-top: 1px solid #c8ccd0; }"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 4, 10, 4);
  layout->setSpacing(18);
  banner_ = new QLabel(tr("VIRTUAL CELL (simulation)"), this);
  banner_->setStyleSheet(
      QStringLiteral("QLabel { background: #ffb300; color: #000; font-weight: bold; padding: 3px "
                     "10px; border-radius: 3px; }"));
  banner_->setToolTip(
      tr("At least one device is simulated: nothing moves, measurements are synthetic."));
  layout->addWidget(banner_);
  for (int i = 0; i < 3; ++i) {
    labels_[i] = new QLabel(this);
    labels_[i]->setTextFormat(Qt::RichText);
    labels_[i]->setWordWrap(true);  // narrow windows wrap instead of growing
    layout->addWidget(labels_[i], 1);
  }
  refresh();
}

void DeviceStatusBar::setStatus(DeviceKind kind, const DeviceStatus& status) {
  status_[static_cast<int>(kind)] = status;
  refresh();
}

bool DeviceStatusBar::showsVirtualBanner() const { return !banner_->isHidden(); }

QString DeviceStatusBar::text(DeviceKind kind) const {
  return labels_[static_cast<int>(kind)]->text();
}

void DeviceStatusBar::refresh() {
  bool any_simulated = false;
  for (int i = 0; i < 3; ++i) {
    const DeviceStatus& s = status_[i];
    any_simulated = any_simulated || s.simulated;
    QString line =
        QStringLiteral("<span style='color:%1; font-size:14pt'>&#9679;</span> <b>%2:</b> %3")
            .arg(StateColour(s.state), DeviceKindName(static_cast<DeviceKind>(i)).toHtmlEscaped(),
                 DeviceStateName(s.state));
    if (!s.address.isEmpty()) line += QStringLiteral(" &mdash; %1").arg(s.address.toHtmlEscaped());
    // "virtual" already says simulated (the banner says it too): "connected - virtual", one line
    // at 1280 px with the application's 11 pt font.
    if (s.simulated && !s.address.contains(QLatin1String("virtual"), Qt::CaseInsensitive))
      line += tr(" (simulated)");
    if (!s.detail.isEmpty() && s.state == DeviceState::kError)
      line +=
          QStringLiteral(": <span style='color:#c62828'>%1</span>").arg(s.detail.toHtmlEscaped());
    labels_[i]->setText(line);
    // The controller state (mode, override, helper) is in the tooltip: in the line it wrapped the
    // strip to two lines at 1280x800 (ui/layout).
    labels_[i]->setToolTip(s.summary.isEmpty() ? s.detail
                                               : s.summary + QStringLiteral("\n") + s.detail);
  }
  banner_->setVisible(any_simulated);
}

}  // namespace drillcal::ui
