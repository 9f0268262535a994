drillcal_add_test(NAME core/workflow SOURCES procedure_test.cpp LINK drillcal_core TIMEOUT 600)
drillcal_add_test(NAME core/workflow_session SOURCES calibration_session_test.cpp LINK drillcal_core)
