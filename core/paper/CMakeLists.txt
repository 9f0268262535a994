drillcal_core_module(
  NAME paper
  SOURCES reproduction.cpp reproduction_calibration.cpp reproduction_detection.cpp
  DEPENDS common geometry calibration model basedetect)
