# One Catch2 main shared by every test executable (compiled once).
add_library(drillcal_catch_main STATIC catch_main.cpp)
target_link_libraries(drillcal_catch_main PUBLIC Catch2::Catch2)
target_include_directories(drillcal_catch_main PUBLIC ${PROJECT_SOURCE_DIR})

foreach(layer core devices ui app installer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
