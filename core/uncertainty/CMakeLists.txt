drillcal_core_module(
  NAME uncertainty
  SOURCES hole_budget.cpp measurement_plan.cpp control_chart.cpp
  DEPENDS common geometry calibration model basedetect)
