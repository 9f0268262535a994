# drillcal_core: plain C++20, no Qt (docs/ARCHITECTURE.md). Each sub-folder adds its sources with
# target_sources(drillcal_core PRIVATE ...).
drillcal_add_library(
  NAME drillcal_core
  SOURCES common/result.cpp
  PUBLIC_LINK Eigen3::Eigen ${OpenCV_LIBS} nlohmann_json::nlohmann_json
  PRIVATE_LINK Ceres::ceres SQLite::SQLite3)

add_subdirectory(geometry)
foreach(area io calibration model basedetect paper vision session export sim workflow)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
