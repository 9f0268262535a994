drillcal_add_test(NAME core/codec SOURCES json_roundtrip_test.cpp LINK drillcal_core)
