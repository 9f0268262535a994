drillcal_core_module(
  NAME calibration
  SOURCES plate.cpp plate_scale.cpp position_calibration.cpp direction_calibration.cpp laser_calibration.cpp
  DEPENDS common geometry PRIVATE_LINK Boost::headers)
