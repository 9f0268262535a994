drillcal_add_test(NAME core/paper SOURCES reproduction_test.cpp LINK drillcal_core)
