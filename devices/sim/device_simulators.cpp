#include "devices/sim/device_simulators.h"

namespace drillcal::devices::sim {

DeviceSimulators::DeviceSimulators(DeviceSimulatorOptions options, QObject* parent)
    : QObject(parent),
      kuka_(std::make_unique<KukaVarProxyServer>(options.kuka)),
      laser_(std::make_unique<KeyenceServer>(options.laser)),
      insight_(std::make_unique<InSightServer>(options.insight)) {
  motion_ = std::make_unique<KrlMotionSimulator>(kuka_.get(), options.motion);
  // The system variables a KRC has and KVP tools read (the handshake simulator has declared the
  // controller state it keeps up to date), and the frames of $config.dat.
  kuka_->DeclareKrcSystemVariables(options.robot_name);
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
