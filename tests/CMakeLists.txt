# One Catch2 main shared by every test executable (compiled once).
add_library(drillcal_catch_main STATIC catch_main.cpp)
target_link_libraries(drillcal_catch_main PUBLIC Catch2::Catch2)
target_include_directories(drillcal_catch_main PUBLIC ${PROJECT_SOURCE_DIR})

add_subdirectory(core)
if(TARGET drillcal_devices AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/devices/CMakeLists.txt)
  add_subdirectory(devices)
endif()
if(TARGET drillcal_ui AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(TARGET drillcal_report AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
# The translations (docs/TRANSLATION.md): the German catalogue of the core's messages.
if(TARGET drillcal_i18n)
  # drillcal_protocols: the device codecs' messages (no Qt, always built with drillcal_i18n).
  drillcal_add_test(NAME i18n SOURCES i18n/core_messages_test.cpp i18n/core_catalogue_test.cpp
                    LINK drillcal_i18n drillcal_protocols)
endif()
# libFuzzer harnesses and the corpus replays (tests/fuzz/CMakeLists.txt: device parsers only when
# drillcal_devices exists).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
foreach(layer app installer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
