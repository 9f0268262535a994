target_sources(drillcal_core PRIVATE rotation.cpp pose.cpp)
