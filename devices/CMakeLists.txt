# drillcal_devices: robot / camera / laser interfaces, protocol codecs (pure), Qt socket adapters and
# loopback simulators. Qt Core + Network + SerialPort only; no widgets (ARCHITECTURE.md).
find_package(Qt6 REQUIRED COMPONENTS Core Network SerialPort)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET aravis-0.8)
endif()

set(DRILLCAL_DEVICES_SOURCES
    common/device_error.cpp
    common/endpoint.cpp
    common/line_reader.cpp
    net/stream_channel.cpp
    robot/krl_value.cpp
    robot/kvp_codec.cpp
    laser/keyence_codec.cpp
    camera/bmp_codec.cpp
    camera/insight_codec.cpp)
if(ARAVIS_FOUND)
  # list(APPEND DRILLCAL_DEVICES_SOURCES camera/aravis_camera.cpp)
else()
  message(STATUS "aravis-0.8 not found: drillcal_devices is built without GigE/USB3 Vision cameras")
endif()

drillcal_add_library(
  NAME drillcal_devices
  SOURCES ${DRILLCAL_DEVICES_SOURCES}
  PUBLIC_LINK drillcal_core Qt6::Core Qt6::Network Qt6::SerialPort)
set_target_properties(drillcal_devices PROPERTIES AUTOMOC ON)
if(ARAVIS_FOUND)
  target_link_libraries(drillcal_devices PRIVATE PkgConfig::ARAVIS)
  target_compile_definitions(drillcal_devices PUBLIC DRILLCAL_HAVE_ARAVIS=1)
endif()
