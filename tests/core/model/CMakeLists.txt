drillcal_add_test(NAME core/model SOURCES measurement_model_test.cpp LINK drillcal_core)
