drillcal_add_test(NAME app/cli SOURCES cli_solve_test.cpp cli_reproduce_test.cpp LINK drillcal_core nlohmann_json::nlohmann_json)
add_dependencies(test_app_cli drillcal-cli)
