# core/vision: synthetic hole images, sub-pixel hole detection, plate recognition (docs/VISION.md).
drillcal_core_module(
  NAME vision
  SOURCES render.cpp edge_model.cpp edge_model_fit.cpp edge_ring_fit.cpp hole_candidates.cpp hole_detector.cpp cramer_rao.cpp plate_recognition.cpp focus_measure.cpp
  DEPENDS common calibration)
