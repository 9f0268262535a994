#pragma once

// The devices of one cell, owned together: the virtual cell (its simulators and the clients on
// them) or a real cell (its strictly read configuration file and the robot, camera and laser
// clients on the addresses given). What every front end needs of them beyond CellIo lives here,
// once: the pre-flight checks, the idle controller poll, the virtual cell's stand-in for the
// operator's hands and the robot write with its preconditions. The GUI's worker thread and
// `drillcal-cli simulate` use it; it blocks the calling thread as the clients do (docs/DEVICES.md).
#include "core/basedetect/acceptance.h"
#include "core/common/audit_sink.h"
#include "core/common/result.h"
#include "core/export/frame_writer.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_io.h"
#include "core/workflow/zone_write.h"
#include "devices/cell/device_cell_io.h"
#include "devices/robot/motion_handshake.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {
class OpenSession;
struct RobotWriteAttempt;
struct FrameRef;
}  // namespace drillcal::workflow

namespace drillcal::devices {

class Camera;
class KeyenceDlEn1Laser;
class KukaRobot;
class VirtualCellHost;

// A real cell as the operator's settings name it.
struct RealCellAddresses {
  std::string robot;             // KUKAVARPROXY HOST:PORT
  std::string camera;            // camera URI (docs/DEVICES.md)
  std::string laser;             // Keyence DL-EN1 HOST:PORT
  std::string cell_config_file;  // the cell configuration (docs/CELL_CONFIG.md)
};

// One check of the pre-flight (and of the Test devices page).
struct DeviceCheck {
  ErrorSource device = ErrorSource::kRobot;  // kRobot, kCamera or kLaser
  std::string label;                         // the device ("KUKA controller 127.0.0.1:7000")
  std::string what;                          // what was read ("$BASE = robot base")
  std::string value;                         // what it got, or the error
  bool ok = false;
  bool blocking = false;  // a failure that keeps a session from starting
  std::string advice;     // what to do when it is not ok
};

// The pre-flight of one device: green only when IT answered as the configuration expects.
struct DeviceContact {
  ErrorSource device = ErrorSource::kRobot;
  std::string label;
  std::string error;  // the first blocking check that failed ("what: value"); empty: answered
  std::string state;  // the robot's controller state when it was read
};
struct ContactReport {
  std::vector<DeviceContact> devices;  // robot, camera, laser
  std::vector<std::string> notes;      // non-blocking checks that failed, with what to check
  std::optional<Error> first_error;    // the first blocking failure, its device as source
};

// The robot's controller state and the helper program's heartbeat, read once.
struct ControllerPoll {
  ControllerState state;
  std::string beat;           // DRILLCAL_BEAT's value
  bool helper_alive = false;  // the beat advanced since the previous poll
};

class CellDevices {
 public:
  // The virtual cell `vc`: starts its simulators and connects the clients to them. Its tolerances
  // are the operator's (`operator_limits`, "Settings"), or without them the defaults.
  static Result<std::unique_ptr<CellDevices>> OpenVirtual(
      const drillcal::sim::VirtualCellConfig& vc,
      const std::optional<BaseAcceptanceLimits>& operator_limits = std::nullopt);
  // A real cell: reads its configuration file strictly (no mistake in it can become a motion),
  // parses the three addresses and opens the clients. The file's limits are the cell's; without
  // them, `operator_limits`. Nothing is contacted yet (Contact does).
  static Result<std::unique_ptr<CellDevices>> OpenReal(const RealCellAddresses& addresses,
                                                       const BaseAcceptanceLimits& operator_limits);
  // The virtual cell only: its configuration with the compensation zones of the JSON file `path`
  // (workflow::WithZonesFile: every problem named with the file and the zone's path). kRefused on a
  // real cell (its cell configuration file holds its zones); the configuration is unchanged on
  // any error.
  Status UseZonesFile(const std::string& path);
  ~CellDevices();
  CellDevices(const CellDevices&) = delete;
  CellDevices& operator=(const CellDevices&) = delete;

  bool is_virtual() const { return host_ != nullptr; }
  VirtualCellHost* host() { return host_.get(); }  // null on a real cell
  KukaRobot& robot() { return *robot_; }
  Camera& camera() { return *camera_; }
  KeyenceDlEn1Laser& laser() { return *laser_; }
  const workflow::CellConfig& config() const { return config_; }
  // Where config().limits come from ("Settings", "the cell configuration file", "defaults").
  const std::string& limits_source() const { return limits_source_; }
  // The cell file's cell_name (empty on the virtual cell).
  const std::string& cell_name() const { return cell_name_; }
  // What a session file records of the cell: the configuration used, the devices, where the
  // limits came from and, on the virtual cell, its scenario.
  nlohmann::json SessionDeviceConfig() const;
  // The device of an error's source ("" for kNone).
  std::string LabelOf(ErrorSource source) const;

  // A CellIo on these devices; every motion goes through `confirm`, every manual action through
  // `op` (see DeviceCellIo).
  std::unique_ptr<DeviceCellIo> MakeIo(DeviceCellIo::ConfirmMotion confirm,
                                       DeviceCellIo::OperatorHandler op) const;

  // Reads each device once and says what it got: robot pose, controller state, $BASE = robot
  // base, $TOOL = TOOL_DATA[1], the helper's heartbeat, BASE_DATA[n] against the nominal base;
  // one camera frame of the configured size; one laser reading.
  std::vector<DeviceCheck> Check();
  // Check() per device: each is green only after it answered as the configuration expects.
  ContactReport Contact();
  // The controller state and the helper heartbeat (the status strip's idle poll); the helper is
  // alive when its beat changed since the previous successful poll.
  Result<ControllerPoll> Poll(int timeout_ms = 1500);
  // The virtual cell's stand-in for the operator's hands (as the technician would place or remove
  // the gauge block); nothing to do on a real cell.
  Status ActAsOperator(const workflow::OperatorRequest& request);
  // Writes frame `ref` of `session` to the robot's BASE_DATA[n] (OpenSession::WriteToRobot: gate,
  // value held now, `confirm`, write, read back through KUKAVARPROXY, all audited), only while the
  // controller allows a write (no motion runs, not in AUT/EXT). `target` receives the controller
  // written to ("KUKA controller 127.0.0.1:7000").
  workflow::RobotWriteAttempt WriteFrame(workflow::OpenSession& session,
                                         const std::string& session_path,
                                         const workflow::FrameRef& ref,
                                         const std::optional<robot_export::Override>& gate_override,
                                         const robot_export::ConfirmWrite& confirm,
                                         std::string* target);
  // Writes the newest frame of every compensation zone of `session` to its own BASE_DATA[n]
  // (workflow::WriteZonesToRobot: one confirmation of every zone, then zone after zone written
  // and read back, all audited) under the same preconditions as WriteFrame.
  workflow::ZoneWriteAttempt WriteZones(workflow::OpenSession& session,
                                        const std::string& session_path,
                                        const std::optional<robot_export::Override>& gate_override,
                                        const workflow::ConfirmZoneWrites& confirm,
                                        std::string* target);

 private:
  CellDevices();
  std::unique_ptr<VirtualCellHost> host_;
  std::unique_ptr<KukaRobot> robot_;
  std::unique_ptr<KeyenceDlEn1Laser> laser_;
  std::unique_ptr<Camera> camera_;
  workflow::CellConfig config_;
  std::string limits_source_;
  std::string cell_name_;
  std::optional<std::string> last_beat_;  // of the previous successful Poll
};

}  // namespace drillcal::devices
