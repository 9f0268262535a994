target_sources(drillcal_core PRIVATE csv.cpp hole_csv.cpp)
