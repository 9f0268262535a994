drillcal_core_module(
  NAME geometry
  SOURCES rotation.cpp pose.cpp
  DEPENDS common)
