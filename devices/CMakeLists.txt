# drillcal_devices: robot / camera / laser interfaces, Qt socket clients on drillcal_protocols and
# loopback simulators. Qt Core + Network + SerialPort only; no widgets (docs/ARCHITECTURE.md).
find_package(Qt6 REQUIRED COMPONENTS Core Network SerialPort)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET aravis-0.8)
endif()

# drillcal_protocols: the byte-level codecs of the devices (bytes in, values or Decoded<T> out), with
# no Qt: the Qt clients below and the fuzzers (tests/fuzz) use them. Not linking Qt is what keeps
# them Qt-free: a Qt include here does not compile.
drillcal_add_library(
  NAME drillcal_protocols
  SOURCES common/device_error.cpp common/endpoint.cpp common/line_reader.cpp robot/krl_value.cpp
          robot/kvp_codec.cpp laser/keyence_codec.cpp camera/insight_codec.cpp camera/bmp_codec.cpp
          camera/camera_uri.cpp
  PUBLIC_LINK drillcal_core_common drillcal_core_geometry)

set(DRILLCAL_DEVICES_SOURCES
    net/stream_channel.cpp
    robot/kvp_client.cpp
    robot/robot.cpp
    robot/kuka_robot.cpp
    robot/kuka_frame_writer.cpp
    robot/motion_handshake.cpp
    laser/laser_sensor.cpp
    laser/keyence_laser.cpp
    camera/camera.cpp
    camera/insight_camera.cpp
    camera/folder_camera.cpp
    camera/open_camera.cpp
    sim/fault_injector.cpp
    sim/kvp_server.cpp
    sim/krl_motion_simulator.cpp
    sim/keyence_server.cpp
    sim/insight_server.cpp
    sim/device_simulators.cpp
    cell/virtual_cell_host.cpp
    cell/device_cell_io.cpp
    cell/cell_devices.cpp)
if(ARAVIS_FOUND)
  list(APPEND DRILLCAL_DEVICES_SOURCES camera/aravis_camera.cpp)
else()
  message(STATUS "aravis-0.8 not found: drillcal_devices is built without GigE/USB3 Vision cameras")
endif()

drillcal_add_library(
  NAME drillcal_devices
  SOURCES ${DRILLCAL_DEVICES_SOURCES}
  PUBLIC_LINK drillcal_protocols drillcal_core Qt6::Core Qt6::Network Qt6::SerialPort)
set_target_properties(drillcal_devices PROPERTIES AUTOMOC ON)
if(ARAVIS_FOUND)
  target_link_libraries(drillcal_devices PRIVATE PkgConfig::ARAVIS)
  target_compile_definitions(drillcal_devices PUBLIC DRILLCAL_HAVE_ARAVIS=1)
endif()
set_property(GLOBAL PROPERTY DRILLCAL_HAVE_ARAVIS ${ARAVIS_FOUND})
