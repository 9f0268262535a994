drillcal_add_test(NAME app/cli SOURCES cli_solve_test.cpp cli_reproduce_test.cpp cli_usage_test.cpp cli_docs_test.cpp cli_export_session_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json)
add_dependencies(test_app_cli drillcal-cli)
if(TARGET drillcal_devices)
  drillcal_add_test(NAME app/simulate SOURCES cli_simulate_test.cpp cli_robot_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json TIMEOUT 600)
  add_dependencies(test_app_simulate drillcal-cli)
endif()
# drillcal-cli users: the PC's user store (docs/ROLES.md).
drillcal_add_test(NAME app/cli_users SOURCES cli_users_test.cpp LINK drillcal_core_auth)
add_dependencies(test_app_cli_users drillcal-cli)
drillcal_add_test(NAME app/cell_config SOURCES cli_cell_config_test.cpp cell_config_doc_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json)
add_dependencies(test_app_cell_config drillcal-cli)
if(TARGET drillcal_devices)
  target_compile_definitions(test_app_cell_config PRIVATE DRILLCAL_HAVE_DEVICES=1)
endif()
# drillcal-cli export, session and detect end to end, each linking what it reads back.
drillcal_add_test(NAME app/cli_export SOURCES cli_export_test.cpp LINK drillcal_core)
add_dependencies(test_app_cli_export drillcal-cli)
drillcal_add_test(NAME app/cli_session SOURCES cli_session_test.cpp LINK drillcal_core drillcal_session_testdata)
target_compile_definitions(test_app_cli_session PRIVATE
  DRILLCAL_SESSION_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/core/session/data")
add_dependencies(test_app_cli_session drillcal-cli)
drillcal_add_test(NAME app/cli_detect SOURCES cli_detect_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json)
add_dependencies(test_app_cli_detect drillcal-cli)
if(TARGET drillcal_devices)
  # robot / laser / camera as processes against simulators served by the test's own event loop.
  drillcal_add_test(NAME app/cli_devices SOURCES cli_devices_test.cpp LINK drillcal_devices TIMEOUT 180)
  add_dependencies(test_app_cli_devices drillcal-cli)
endif()
if(TARGET drillcal_devices)
  # drillcal-cli headcheck on the virtual cell and against an unreachable real cell.
  drillcal_add_test(NAME app/cli_headcheck SOURCES cli_headcheck_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json TIMEOUT 300)
  add_dependencies(test_app_cli_headcheck drillcal-cli)
endif()
# Exports for quality systems (core/quality, drillcal-cli export-quality); the JSON is validated
# with python3-jsonschema against docs/session-result.schema.json.
drillcal_add_test(NAME app/quality_export SOURCES quality_export_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json TIMEOUT 600)
add_dependencies(test_app_quality_export drillcal-cli)
# drillcal-cli library against a real PostgreSQL 15 server in a temporary folder (core/plant).
drillcal_add_test(NAME app/cli_library SOURCES cli_library_test.cpp
  LINK drillcal_core drillcal_plant_testserver drillcal_session_testdata nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(test_app_cli_library drillcal-cli)
# drillcal-cli users --db against a real PostgreSQL 15 server (the plant's users).
drillcal_add_test(NAME app/cli_users_plant SOURCES cli_users_plant_test.cpp
  LINK drillcal_core drillcal_plant_testserver TIMEOUT 300)
add_dependencies(test_app_cli_users_plant drillcal-cli)
