drillcal_add_test(NAME core/vision SOURCES render_test.cpp edge_model_fit_test.cpp hole_detector_test.cpp plate_recognition_test.cpp
                  cramer_rao_test.cpp focus_measure_test.cpp edge_profile_test.cpp LINK drillcal_core)
