target_sources(drillcal_core PRIVATE rotation.cpp pose.cpp similarity2d.cpp)
