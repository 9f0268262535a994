drillcal_core_module(
  NAME io
  SOURCES csv.cpp hole_csv.cpp
  DEPENDS common basedetect)
