target_sources(drillcal_core PRIVATE plate.cpp plate_scale.cpp position_calibration.cpp direction_calibration.cpp
                                     laser_calibration.cpp)
