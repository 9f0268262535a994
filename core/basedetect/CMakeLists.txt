target_sources(drillcal_core PRIVATE hole_frames.cpp base_detection.cpp ceres_refine.cpp acceptance.cpp)
