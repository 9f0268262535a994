drillcal_add_test(NAME core/calibration SOURCES plate_scale_test.cpp position_calibration_test.cpp
                  direction_calibration_test.cpp laser_calibration_test.cpp LINK drillcal_core)
