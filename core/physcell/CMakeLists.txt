# core/physcell: an independent, imperfect virtual cell (issue 13, item 5). Its forward model
# (pinhole camera with Brown-Conrady distortion and a tilted sensor, a laser ray, a robot with an
# absolute-accuracy field, toleranced plate and part, temperature) is written without the solver's
# code: it may use only plain rotation conversions (core/geometry) and OpenCV's image filters.
drillcal_core_module(
  NAME physcell
  SOURCES pinhole_camera.cpp physical_cell.cpp
  DEPENDS common geometry)
