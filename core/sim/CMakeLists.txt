drillcal_core_module(
  NAME sim
  SOURCES virtual_cell_config.cpp virtual_cell.cpp
  DEPENDS common geometry calibration model basedetect vision codec)
