# drillcal_core: plain C++20, no Qt. One static library per module (drillcal_core_<module>), each
# declaring the modules it may use; the arrows and where new code goes are in docs/ARCHITECTURE.md.
# Before a module compiles, cmake/CheckCoreLayers.cmake checks its includes against that
# declaration, so an include that runs up a layer (or into Qt, ui/, devices/, app/) fails the build.
# drillcal_core links every module, for the app, the GUI and the tests.

# drillcal_core_module(NAME m SOURCES ... [DEPENDS module ...] [PUBLIC_LINK ...] [PRIVATE_LINK ...])
function(drillcal_core_module)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;DEPENDS;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target drillcal_core_${ARG_NAME})
  set(deps "")
  foreach(d IN LISTS ARG_DEPENDS)
    list(APPEND deps drillcal_core_${d})
  endforeach()
  drillcal_add_library(NAME ${target} SOURCES ${ARG_SOURCES} PUBLIC_LINK ${deps} ${ARG_PUBLIC_LINK}
                       PRIVATE_LINK ${ARG_PRIVATE_LINK})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h"
       "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  string(REPLACE ";" "," allowed "${ARG_DEPENDS}")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layers_${ARG_NAME}.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DMODULE=${ARG_NAME} -DALLOWED=${allowed}
            -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DSTAMP=${stamp}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake
    COMMENT "Checking the includes of core/${ARG_NAME} against its declared modules"
    VERBATIM)
  add_custom_target(${target}_layers DEPENDS ${stamp})
  add_dependencies(${target} ${target}_layers)
  set_property(GLOBAL APPEND PROPERTY DRILLCAL_CORE_MODULES ${target})
endfunction()

# Bottom to top; each folder's CMakeLists.txt declares its module.
foreach(area common geometry physcell calibration model basedetect uncertainty io vision codec auth paper session export quality sim workflow plant)
  add_subdirectory(${area})
endforeach()

add_library(drillcal_core INTERFACE)
get_property(modules GLOBAL PROPERTY DRILLCAL_CORE_MODULES)
target_link_libraries(drillcal_core INTERFACE ${modules})
