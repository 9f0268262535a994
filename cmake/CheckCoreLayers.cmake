# cmake -DMODULE=session -DALLOWED=common,geometry -DDIR=<core/session> [-DSTAMP=<file>] -P CheckCoreLayers.cmake
#
# The layering check of one core module (docs/ARCHITECTURE.md): every "core/<m>/..." include in
# DIR's .h/.cpp files must name the module itself or one it declares (ALLOWED, from
# drillcal_core_module(... DEPENDS ...)); core/ includes no Qt, ui/, devices/ or app/ header.
# Runs at build time before the module compiles, so an upward include fails the build with the
# file, line and the rule it breaks. Touches STAMP when the module is clean.
if(NOT MODULE OR NOT DIR)
  message(FATAL_ERROR "CheckCoreLayers.cmake: MODULE and DIR are required")
endif()
string(REPLACE "," ";" allowed "${ALLOWED}")
list(APPEND allowed ${MODULE})
file(GLOB_RECURSE files LIST_DIRECTORIES false "${DIR}/*.h" "${DIR}/*.cpp")
set(problems "")
foreach(f IN LISTS files)
  file(STRINGS "${f}" lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      continue()
    endif()
    set(inc "${CMAKE_MATCH_1}")
    if(inc MATCHES "^core/([a-z_]+)/")
      set(m "${CMAKE_MATCH_1}")
      list(FIND allowed "${m}" found)
      if(found EQUAL -1)
        string(REPLACE ";" ", " allowed_text "${allowed}")
        string(APPEND problems
               "${f}:${n}: includes ${inc}, but core/${MODULE} may use only core/{${allowed_text}} "
               "(add the dependency to its drillcal_core_module(DEPENDS ...) if it is not upward)\n")
      endif()
    elseif(inc MATCHES "^(Q[A-Za-z]+|ui/|devices/|app/)")
      string(APPEND problems "${f}:${n}: includes ${inc}: core/ has no Qt and no ui/, devices/ or app/ code\n")
    endif()
  endforeach()
endforeach()
if(problems)
  message(NOTICE "${problems}")  # unwrapped: one line per include, file:line first
  message(FATAL_ERROR "layering check of core/${MODULE} failed (the includes above)")
endif()
if(STAMP)
  file(TOUCH "${STAMP}")
endif()
