# The plant library (core/plant) against a real PostgreSQL 15 server that pg_test_server starts in
# a temporary folder (as the postgres user when the tests run as root).
add_library(drillcal_plant_testserver STATIC pg_test_server.cpp)
target_link_libraries(drillcal_plant_testserver PUBLIC drillcal_core)
target_include_directories(drillcal_plant_testserver PUBLIC ${PROJECT_SOURCE_DIR})
drillcal_set_warnings(drillcal_plant_testserver)

drillcal_add_test(NAME core/plant SOURCES plant_publish_test.cpp plant_review_test.cpp plant_users_test.cpp
  LINK drillcal_core drillcal_plant_testserver drillcal_session_testdata TIMEOUT 300)
