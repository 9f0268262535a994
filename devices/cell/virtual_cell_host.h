#pragma once

// The virtual cell served through the real protocol simulators: its robot behind a KUKAVARPROXY
// server running the drillcal motion handshake, its laser behind a Keyence DL-EN1 server and its
// camera behind a Cognex In-Sight server. Simulation mode connects the real clients to these
// ports, so it exercises the same client code as a real cell.
#include "core/sim/virtual_cell.h"
#include "devices/sim/device_simulators.h"

#include <QObject>

#include <memory>

namespace drillcal::devices {

// KRL variable (REAL, mm) through which an operator action is simulated: the height of the gauge
// block under the laser spot; a negative value means no gauge. Only the virtual cell has it.
inline constexpr const char* kSimGaugeVariable = "DRILLCAL_SIM_GAUGE";

class VirtualCellHost : public QObject {
  Q_OBJECT
 public:
  explicit VirtualCellHost(drillcal::sim::VirtualCellConfig config,
                           sim::DeviceSimulatorOptions options = {}, QObject* parent = nullptr);
  ~VirtualCellHost() override;
  // Starts the three servers on 127.0.0.1 (ports 0: free ports); returns the bound ports.
  Result<sim::SimulatorPorts> Start(const sim::SimulatorPorts& requested = {});
  void Stop();
  drillcal::sim::VirtualCell& cell() { return *cell_; }
  sim::DeviceSimulators& simulators() { return *sims_; }

 private:
  std::unique_ptr<drillcal::sim::VirtualCell> cell_;
  std::unique_ptr<sim::DeviceSimulators> sims_;
};

}  // namespace drillcal::devices
