# Builds the .deb with CPack, unpacks it with dpkg -x into a temporary root and runs the
# packaged drillcal-cli --version from there.
add_test(NAME installer/deb_unpacks_and_runs
         COMMAND ${PROJECT_SOURCE_DIR}/installer/test_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(installer/deb_unpacks_and_runs PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
