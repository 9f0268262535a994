drillcal_add_test(NAME core/basedetect SOURCES base_detection_test.cpp degenerate_input_test.cpp covariance_test.cpp
                  acceptance_test.cpp LINK drillcal_core)
