drillcal_add_test(NAME core/common SOURCES format_test.cpp LINK drillcal_core)
