drillcal_add_test(NAME core/vision SOURCES render_test.cpp edge_model_fit_test.cpp hole_detector_test.cpp plate_recognition_test.cpp
                  cramer_rao_test.cpp focus_measure_test.cpp LINK drillcal_core)
# End-to-end tests of `drillcal-cli detect` (app/cli/cmd_detect.cpp, owned by the vision work).
if(TARGET drillcal-cli)
  drillcal_add_test(NAME app/cli_detect SOURCES cli_detect_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json)
  add_dependencies(test_app_cli_detect drillcal-cli)
endif()
