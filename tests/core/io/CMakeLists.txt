drillcal_add_test(NAME core/io SOURCES csv_test.cpp LINK drillcal_core)
