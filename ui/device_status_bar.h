#pragma once

#include <QFrame>
#include <QString>

#include <array>

class QLabel;

namespace drillcal::ui {

// The three devices of a cell.
enum class DeviceKind { kRobot = 0, kCamera = 1, kLaser = 2 };

// Connection state of one device as devices/ reports it.
enum class DeviceState { kNotConnected, kConnecting, kConnected, kError };

// "Robot" / "Camera" / "Laser".
QString DeviceKindName(DeviceKind kind);
// "not connected" / "connecting" / "connected" / "error".
QString DeviceStateName(DeviceState state);

// What the status bar shows for one device.
struct DeviceStatus {
  DeviceState state = DeviceState::kNotConnected;
  QString address;         // "192.168.0.10:7000", or "virtual"
  QString detail;          // last error or model, shown as tooltip and after the state
  QString summary;         // shown after the address while connected ("T1, override 100 %, ...")
  bool simulated = false;  // the device is the virtual cell's simulator
};

// Always-visible strip with the state and address of robot, camera and laser, and a banner
// "VIRTUAL CELL (simulation)" whenever a simulated device is configured.
class DeviceStatusBar : public QFrame {
  Q_OBJECT
 public:
  explicit DeviceStatusBar(QWidget* parent = nullptr);

  // Updates one device (GUI thread; connect devices' queued signals here).
  void setStatus(DeviceKind kind, const DeviceStatus& status);
  const DeviceStatus& status(DeviceKind kind) const { return status_[static_cast<int>(kind)]; }
  // True while the virtual-cell banner is shown.
  bool showsVirtualBanner() const;
  // The text of one device's entry (for tests and accessibility).
  QString text(DeviceKind kind) const;

 private:
  void refresh();

  std::array<DeviceStatus, 3> status_;
  std::array<QLabel*, 3> labels_{};
  QLabel* banner_ = nullptr;
};

}  // namespace drillcal::ui
