# The layering check (cmake/CheckCoreLayers.cmake) fails on what it is there to catch; the build
# runs it on every real module before compiling it.
add_test(NAME "core/layers/an include that runs up a layer fails with file, line and the rule"
         COMMAND ${CMAKE_COMMAND} -DMODULE=geometry -DALLOWED=common
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/upward -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
set_tests_properties("core/layers/an include that runs up a layer fails with file, line and the rule"
  PROPERTIES PASS_REGULAR_EXPRESSION
  "upward.h:5: includes core/session/session_writer.h, but core/geometry may use only core/.common, geometry.")
add_test(NAME "core/layers/a Qt include in core fails"
         COMMAND ${CMAKE_COMMAND} -DMODULE=geometry -DALLOWED=common
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/qt -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
set_tests_properties("core/layers/a Qt include in core fails" PROPERTIES PASS_REGULAR_EXPRESSION
  "qt.h:4: includes QString: core/ has no Qt")
add_test(NAME "core/layers/the declared modules of a clean folder pass"
         COMMAND ${CMAKE_COMMAND} -DMODULE=geometry -DALLOWED=common,session
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/upward -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
