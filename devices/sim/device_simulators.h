#pragma once
// All loopback simulators of a cell in one object: a KUKAVARPROXY server with the drillcal motion
// handshake, a Keyence DL-EN1 server and a Cognex In-Sight server. The virtual cell plugs its
// physics in through the providers and hooks of each (see the accessors), and the real clients
// connect to the bound ports, so simulation mode runs the same client code as a real cell.

#include "core/common/result.h"
#include "devices/common/endpoint.h"
#include "devices/sim/insight_server.h"
#include "devices/sim/keyence_server.h"
#include "devices/sim/krl_motion_simulator.h"
#include "devices/sim/kvp_server.h"

#include <QObject>

#include <cstdint>
#include <memory>
#include <string>

namespace drillcal::devices::sim {

// Ports of the three servers (0 when asking means "pick a free port").
struct SimulatorPorts {
  uint16_t kuka = 0;
  uint16_t laser = 0;
  uint16_t insight = 0;
};

// Options of every simulator.
struct DeviceSimulatorOptions {
  KukaVarProxyServer::Options kuka;          // client limit, idle timeout, the proxy's variant
  std::string robot_name = "KR500R2830 MT";  // $ROBNAME[]
  KrlMotionSimulator::Options motion;
  KeyenceServer::Options laser;
  InSightServer::Options insight;
};

// The three simulators of a cell, started and stopped together.
class DeviceSimulators : public QObject {
  Q_OBJECT

 public:
  explicit DeviceSimulators(DeviceSimulatorOptions options = {}, QObject* parent = nullptr);
  ~DeviceSimulators() override;

  // Starts all three servers on `host`; returns the bound ports. On failure nothing keeps running.
  Result<SimulatorPorts> Start(const SimulatorPorts& requested = {},
                               const std::string& host = "127.0.0.1");
  // Stops all servers and closes their sessions.
  void Stop();
  // Bound ports (zeros before Start).
  SimulatorPorts ports() const { return ports_; }
  // Client endpoints of the running servers.
  HostPort kuka_endpoint() const { return {host_, ports_.kuka}; }
  HostPort laser_endpoint() const { return {host_, ports_.laser}; }
  HostPort insight_endpoint() const { return {host_, ports_.insight}; }
  // "insight://127.0.0.1:PORT" for OpenCamera.
  std::string insight_uri() const;

  // The servers, for providers, hooks and fault plans.
  KukaVarProxyServer& kuka() { return *kuka_; }
  KrlMotionSimulator& motion() { return *motion_; }
  KeyenceServer& laser() { return *laser_; }
  InSightServer& insight() { return *insight_; }

 private:
  std::unique_ptr<KukaVarProxyServer> kuka_;
  std::unique_ptr<KrlMotionSimulator> motion_;
  std::unique_ptr<KeyenceServer> laser_;
  std::unique_ptr<InSightServer> insight_;
  SimulatorPorts ports_;
  std::string host_ = "127.0.0.1";
};

}  // namespace drillcal::devices::sim
