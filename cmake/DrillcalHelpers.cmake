# Helpers that keep every folder's CMakeLists.txt to a few lines (after COLMAP's CMakeHelper.cmake).

# Common warnings for project targets.
function(drillcal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()

# drillcal_add_library(NAME name SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# A static library whose include root is the repository root, so headers are included as
# "core/geometry/pose.h".
function(drillcal_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${ARG_NAME} STATIC ${ARG_SOURCES})
  target_include_directories(${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  set_target_properties(${ARG_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  drillcal_set_warnings(${ARG_NAME})
endfunction()

# drillcal_add_test(NAME core/geometry SOURCES ... LINK ... [PREFIX core/] [ENV ...])
# One Catch2 executable; every TEST_CASE becomes a CTest test named "<NAME>/<test case>".
function(drillcal_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LINK;ENV;LABELS" ${ARGN})
  string(REPLACE "/" "_" exe "test_${ARG_NAME}")
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE drillcal_catch_main ${ARG_LINK})
  target_compile_definitions(${exe} PRIVATE DRILLCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            DRILLCAL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  drillcal_set_warnings(${exe})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(props TIMEOUT ${ARG_TIMEOUT})
  if(ARG_ENV)
    # A list value must reach set_tests_properties as one argument.
    string(REPLACE ";" "\\;" env_escaped "${ARG_ENV}")
    list(APPEND props ENVIRONMENT "${env_escaped}")
  endif()
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  if(ARG_NAME MATCHES "^ui/")
    # Each UI test process gets an X server of its own (tests/ui/own_display.sh says why).
    set_target_properties(${exe} PROPERTIES CROSSCOMPILING_EMULATOR
                                            "${PROJECT_SOURCE_DIR}/tests/ui/own_display.sh")
  endif()
  # -w NoTests: a test name that matches no test case (a ";" in a name splits it) fails
  # instead of passing with "No tests ran".
  catch_discover_tests(${exe} TEST_PREFIX "${ARG_NAME}/" EXTRA_ARGS -w NoTests PROPERTIES ${props}
                       DISCOVERY_TIMEOUT 60)
endfunction()
