# libFuzzer harnesses of the parsers of outside input (docs/FUZZING.md). Every harness is built
#  - always as <name>_replay (replay_main.cpp): CTest fuzz/replay/<name> runs it on every file of
#    corpus/<name>, so each checked-in corpus file (seeds, minimised corpus, reproducers of fixed
#    bugs) is replayed by the normal gcc build;
#  - with -DDRILLCAL_FUZZ=ON and clang as <name>_fuzz, a libFuzzer binary (scripts/fuzz.sh).

set(DRILLCAL_FUZZ_CORE hole_csv scenario_json cell_config session_payload frame_export)
set(DRILLCAL_FUZZ_DEVICES krl_value kvp_codec keyence_codec insight_codec bmp_codec camera_uri endpoint)

set(DRILLCAL_FUZZ_LIBFUZZER OFF)
if(DRILLCAL_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(DRILLCAL_FUZZ_LIBFUZZER ON)
endif()

add_library(drillcal_fuzz_replay_main STATIC replay_main.cpp)

function(drillcal_add_fuzzer name lib)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_executable(${name}_replay ${src})
  target_link_libraries(${name}_replay PRIVATE drillcal_fuzz_replay_main ${lib})
  target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  drillcal_set_warnings(${name}_replay)
  add_test(NAME fuzz/replay/${name} COMMAND ${name}_replay ${corpus})
  set_tests_properties(fuzz/replay/${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  if(DRILLCAL_FUZZ_LIBFUZZER)
    add_executable(${name}_fuzz ${src})
    target_link_libraries(${name}_fuzz PRIVATE ${lib})
    target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    drillcal_set_warnings(${name}_fuzz)
  endif()
endfunction()

foreach(name ${DRILLCAL_FUZZ_CORE})
  drillcal_add_fuzzer(${name} drillcal_core)
endforeach()
if(TARGET drillcal_protocols)  # the device codecs alone: no Qt in a fuzzer
  foreach(name ${DRILLCAL_FUZZ_DEVICES})
    drillcal_add_fuzzer(${name} drillcal_protocols)
  endforeach()
endif()
