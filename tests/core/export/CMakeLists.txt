drillcal_add_test(NAME core/export SOURCES frame_export_test.cpp plausibility_gate_test.cpp LINK drillcal_core)

# drillcal-cli export ... end to end (kept with the export tests; CTest names app/cli_export/...).
if(TARGET drillcal-cli)
  drillcal_add_test(NAME app/cli_export SOURCES cli_export_test.cpp LINK drillcal_core)
  add_dependencies(test_app_cli_export drillcal-cli)
endif()
