cmake_minimum_required(VERSION 3.25)
# Language C is needed by VTK's MPI target (see docs/ARCHITECTURE.md).
project(drillcal VERSION 0.1.0 DESCRIPTION "Vision-based base detection for robot drilling cells"
        HOMEPAGE_URL "https://example.invalid/drillcal" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(DRILLCAL_BUILD_TESTS "Build the test executables" ON)
option(DRILLCAL_BUILD_GUI "Build the Qt/VTK operator application" ON)
option(DRILLCAL_BUILD_DEVICES "Build the Qt device layer" ON)
# libFuzzer harnesses of the input parsers (tests/fuzz, docs/FUZZING.md); clang only. Every target
# of the build is instrumented (coverage, ASan, UBSan), so use a separate build directory.
option(DRILLCAL_FUZZ "Build the libFuzzer harnesses (clang; instruments everything)" OFF)
if(DRILLCAL_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "DRILLCAL_FUZZ needs clang (CXX=clang++-14); only the corpus replays are built")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(DrillcalHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Ceres 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math distributions (chi-square test)

if(DRILLCAL_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()

# Version string compiled into every binary (drillcal-cli --version, session files).
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/drillcal/version.h @ONLY)

add_subdirectory(core)
if(DRILLCAL_BUILD_DEVICES AND EXISTS ${CMAKE_SOURCE_DIR}/devices/CMakeLists.txt)
  add_subdirectory(devices)
endif()
# The interface language (Qt Linguist translations, the core messages' catalogue; docs/TRANSLATION.md).
if((DRILLCAL_BUILD_DEVICES OR DRILLCAL_BUILD_GUI) AND EXISTS ${CMAKE_SOURCE_DIR}/i18n/CMakeLists.txt)
  # Found here, not in i18n/: its compiled-in translations (resource objects) name Qt's targets in
  # every directory that links it.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core LinguistTools)
  add_subdirectory(i18n)
endif()
# The session report (PDF, QtGui; docs/REPORT.md): for drillcal-cli report and the review.
if((DRILLCAL_BUILD_DEVICES OR DRILLCAL_BUILD_GUI) AND EXISTS ${CMAKE_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
if(DRILLCAL_BUILD_GUI AND EXISTS ${CMAKE_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(DRILLCAL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(installer)
