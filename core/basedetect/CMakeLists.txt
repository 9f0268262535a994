drillcal_core_module(
  NAME basedetect
  SOURCES hole_frames.cpp base_detection.cpp base_detection_types.cpp ceres_refine.cpp acceptance.cpp
  DEPENDS common geometry PRIVATE_LINK Ceres::ceres Boost::headers)
