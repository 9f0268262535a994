# Benchmarks (docs/ARCHITECTURE.md: programs that print ratios against a baseline run in the same process).
add_executable(bench_vision bench_vision.cpp vision_sets.cpp)
target_link_libraries(bench_vision PRIVATE drillcal_core)
target_include_directories(bench_vision PRIVATE ${PROJECT_SOURCE_DIR})
drillcal_set_warnings(bench_vision)
if(DRILLCAL_BUILD_TESTS)
  # Smoke run (2 plates per set, a few seconds): the program runs and prints its table; the
  # numbers are not judged here.
  add_test(NAME bench/vision_smoke COMMAND bench_vision --quick)
  set_tests_properties(bench/vision_smoke PROPERTIES TIMEOUT 120)
endif()

add_executable(bench_uncertainty bench_uncertainty.cpp)
target_link_libraries(bench_uncertainty PRIVATE drillcal_core CLI11::CLI11)
target_include_directories(bench_uncertainty PRIVATE ${PROJECT_SOURCE_DIR})
drillcal_set_warnings(bench_uncertainty)
if(DRILLCAL_BUILD_TESTS)
  # The loose coverage check of docs/UNCERTAINTY.md: 20 seeds of the KR 500-like cell; every
  # method's 95 % radius must hold at least 80 % of the program holes' actual errors (the full
  # 200-seed run is the benchmark, not a test).
  add_test(NAME bench/uncertainty_coverage
           COMMAND bench_uncertainty --seeds 20 --scenario kr500 --min-coverage 0.80)
  set_tests_properties(bench/uncertainty_coverage PROPERTIES TIMEOUT 600)
  # The same on the independent physical cell with every real-cell effect (docs/UNCERTAINTY.md,
  # "The independent cell"): scored where a drill lands against where the hole really is.
  add_test(NAME bench/uncertainty_coverage_physical
           COMMAND bench_uncertainty --seeds 20 --scenario physical --min-coverage 0.80)
  set_tests_properties(bench/uncertainty_coverage_physical PROPERTIES TIMEOUT 600)
endif()

add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE drillcal_core CLI11::CLI11)
target_include_directories(bench_plan PRIVATE ${PROJECT_SOURCE_DIR})
drillcal_set_warnings(bench_plan)
if(DRILLCAL_BUILD_TESTS)
  # The loose check of the plan predictor (docs/UNCERTAINTY.md, "Plan for the tolerance"): 12
  # seeds of the KR 500-like cell, 2 captures per hole; the plan "K=2, 4 fit holes" must hold the
  # worst program hole inside its predicted 99 % radius in at least 10 of 12 seeds, and its u
  # within 10 % of the measured run's (the full 200-seed run is the benchmark, not a test).
  add_test(NAME bench/plan_coverage
           COMMAND bench_plan --seeds 12 --max-repeats 2 --holes 4 --check-plan 2,4,0.83)
  set_tests_properties(bench/plan_coverage PROPERTIES TIMEOUT 600)
endif()

add_executable(bench_zones bench_zones.cpp)
target_link_libraries(bench_zones PRIVATE drillcal_core CLI11::CLI11)
target_include_directories(bench_zones PRIVATE ${PROJECT_SOURCE_DIR})
drillcal_set_warnings(bench_zones)
if(DRILLCAL_BUILD_TESTS)
  # Smoke run of the zones table (docs/UNCERTAINTY.md, "Zones"): 3 seeds of the bent 3 m part;
  # the zones' median worst hole must beat the one rigid frame's.
  add_test(NAME bench/zones_smoke COMMAND bench_zones --seeds 3 --check)
  set_tests_properties(bench/zones_smoke PROPERTIES TIMEOUT 300)
endif()

if(TARGET drillcal_devices)
  # Frames per second a live view with detection overlay receives from each camera source, and
  # the detector's time against HoughCircles on the same frames (docs/DEVICES.md, "Live
  # streaming").
  find_package(Qt6 REQUIRED COMPONENTS Gui)
  add_executable(bench_live bench_live.cpp)
  target_link_libraries(bench_live PRIVATE drillcal_devices drillcal_core Qt6::Gui)
  target_include_directories(bench_live PRIVATE ${PROJECT_SOURCE_DIR})
  drillcal_set_warnings(bench_live)
  if(DRILLCAL_BUILD_TESTS)
    # Smoke run (2 s per source): every source streams and the table is printed; the numbers are
    # not judged. The fake camera's machine-wide lock serialises it with devices/aravis.
    add_test(NAME bench/live_smoke COMMAND bench_live --quick)
    set_tests_properties(bench/live_smoke PROPERTIES TIMEOUT 180)
  endif()
endif()

if(TARGET drillcal_i18n)
  # What showing a core message in German costs (docs/TRANSLATION.md, "Cost"): i18n::CoreText
  # against Qt's own lookup of a screen text and a plain copy, in the same process.
  add_executable(bench_i18n bench_i18n.cpp)
  target_link_libraries(bench_i18n PRIVATE drillcal_i18n CLI11::CLI11)
  target_include_directories(bench_i18n PRIVATE ${PROJECT_SOURCE_DIR})
  drillcal_set_warnings(bench_i18n)
  if(DRILLCAL_BUILD_TESTS)
    add_test(NAME bench/i18n_smoke COMMAND bench_i18n --repeat 20)
    set_tests_properties(bench/i18n_smoke PROPERTIES TIMEOUT 120)
  endif()
endif()

if(DRILLCAL_BUILD_TESTS)
  # The review's plant-database listing, first page against every session (docs/PLANT_LIBRARY.md);
  # starts its own PostgreSQL server (the plant tests' pg_test_server). Smoke run: 30 sessions.
  add_executable(bench_plant bench_plant.cpp)
  target_link_libraries(bench_plant PRIVATE drillcal_core drillcal_plant_testserver
                        drillcal_session_testdata CLI11::CLI11)
  target_include_directories(bench_plant PRIVATE ${PROJECT_SOURCE_DIR})
  drillcal_set_warnings(bench_plant)
  add_test(NAME bench/plant_paging_smoke COMMAND bench_plant --sessions 30 --page 10)
  set_tests_properties(bench/plant_paging_smoke PROPERTIES TIMEOUT 300)
endif()
