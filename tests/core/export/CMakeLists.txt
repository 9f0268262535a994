drillcal_add_test(NAME core/export SOURCES frame_export_test.cpp plausibility_gate_test.cpp zone_export_test.cpp LINK drillcal_core)
