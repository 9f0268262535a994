drillcal_core_module(
  NAME uncertainty
  SOURCES hole_budget.cpp
  DEPENDS common geometry calibration model basedetect)
