# Result/Error, formatting, the audit sink interface. Below every other module.
drillcal_core_module(NAME common SOURCES result.cpp
                     PUBLIC_LINK Eigen3::Eigen ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
