drillcal_core_module(
  NAME model
  SOURCES measurement_model.cpp
  DEPENDS common geometry calibration)
