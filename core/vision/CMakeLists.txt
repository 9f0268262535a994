# core/vision: synthetic hole images, sub-pixel hole detection, plate recognition (docs/VISION.md).
target_sources(drillcal_core PRIVATE render.cpp edge_model_fit.cpp hole_candidates.cpp hole_detector.cpp cramer_rao.cpp
                                     plate_recognition.cpp focus_measure.cpp)
