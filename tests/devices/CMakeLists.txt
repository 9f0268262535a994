# devices/: protocol codecs byte by byte, clients against the loopback simulators with every
# fault and the Aravis fake camera (the device commands of drillcal-cli: tests/app, app/cli_devices).
drillcal_add_test(NAME devices/codecs
                  SOURCES krl_value_test.cpp kvp_codec_test.cpp keyence_codec_test.cpp bmp_codec_test.cpp
                          insight_codec_test.cpp endpoint_test.cpp camera_uri_test.cpp krl_program_test.cpp
                  LINK drillcal_devices)
target_compile_definitions(test_devices_codecs PRIVATE DRILLCAL_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
drillcal_add_test(NAME devices/clients
                  SOURCES kvp_client_test.cpp kuka_robot_test.cpp keyence_laser_test.cpp insight_camera_test.cpp
                          folder_camera_test.cpp pending_test.cpp device_simulators_test.cpp kuka_frame_writer_test.cpp
                  LINK drillcal_devices)
# A zoned part's bases on the KUKAVARPROXY simulator (docs/CELL_CONFIG.md, "Zones").
drillcal_add_test(NAME devices/zone_writer SOURCES zone_frame_writer_test.cpp LINK drillcal_devices)
get_property(DRILLCAL_HAVE_ARAVIS GLOBAL PROPERTY DRILLCAL_HAVE_ARAVIS)
if(DRILLCAL_HAVE_ARAVIS)
  # One test case drives arv-fake-gv-camera-0.8; a machine-wide lock in the test serialises runs.
  drillcal_add_test(NAME devices/aravis SOURCES aravis_camera_test.cpp LINK drillcal_devices TIMEOUT 120)
endif()
