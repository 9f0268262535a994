drillcal_add_test(NAME core/auth SOURCES user_store_test.cpp LINK drillcal_core_auth)
