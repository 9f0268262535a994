#include "devices/sim/device_simulators.h"

namespace drillcal::devices::sim {

DeviceSimulators::DeviceSimulators(DeviceSimulatorOptions options, QObject* parent)
    : QObject(parent),
      kuka_(std::make_unique<KukaVarProxyServer>()),
      laser_(std::make_unique<KeyenceServer>(options.laser)),
      insight_(std::make_unique<InSightServer>(options.insight)) {
  motion_ = std::make_unique<KrlMotionSimulator>(kuka_.get(), options.motion);
  // The frames a measuring robot program works with.
  for (int n = 1; n <= 32; ++n) {
    kuka_->SetVariable("BASE_DATA[" + std::to_string(n) + "]",
                       "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
    // $config.dat: DECL CHAR BASE_NAME[32,24]
    kuka_->SetVariable("BASE_NAME[" + std::to_string(n) + ",]", "\" \"");
  }
  for (int n = 1; n <= 16; ++n) {
    // $config.dat: DECL FRAME TOOL_DATA[16]; TOOL_DATA[1] is the measuring head the helper selects.
    kuka_->SetVariable("TOOL_DATA[" + std::to_string(n) + "]",
                       "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
    kuka_->SetVariable("TOOL_NAME[" + std::to_string(n) + ",]", "\" \"");
  }
  kuka_->SetVariable("$BASE", "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
  kuka_->SetVariable("$TOOL", "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
  kuka_->SetReadOnly("$BASE");
  kuka_->SetReadOnly("$TOOL");
  kuka_->SetVariable("$ROBNAME[]", "\"KR500R2830 MT\"");
  kuka_->SetReadOnly("$ROBNAME[]");
}

DeviceSimulators::~DeviceSimulators() { Stop(); }

Result<SimulatorPorts> DeviceSimulators::Start(const SimulatorPorts& requested,
                                               const std::string& host) {
  Stop();
  host_ = host;
  auto k = kuka_->Listen(host, requested.kuka);
  if (!k.ok()) return MakeError(k.error().code, "KUKAVARPROXY " + k.error().message);
  auto l = laser_->Listen(host, requested.laser);
  if (!l.ok()) {
    Stop();
    return MakeError(l.error().code, "DL-EN1 " + l.error().message);
  }
  auto i = insight_->Listen(host, requested.insight);
  if (!i.ok()) {
    Stop();
    return MakeError(i.error().code, "In-Sight " + i.error().message);
  }
  ports_ = SimulatorPorts{*k, *l, *i};
  return ports_;
}

void DeviceSimulators::Stop() {
  kuka_->Close();
  laser_->Close();
  insight_->Close();
  ports_ = SimulatorPorts{};
}

std::string DeviceSimulators::insight_uri() const {
  return "insight://" + insight_endpoint().ToString();
}

}  // namespace drillcal::devices::sim
