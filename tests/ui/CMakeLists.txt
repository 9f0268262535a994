# UI tests drive real widgets; they need a display with OpenGL: every test process runs on an Xvfb
# server of its own (tests/ui/own_display.sh, set in drillcal_add_test), so parallel tests cannot
# take each other's keyboard focus. The no-OpenGL path runs on the offscreen platform on purpose.
if(NOT TARGET drillcal_ui)  # DRILLCAL_BUILD_GUI=OFF
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Network)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore FiltersSources RenderingCore RenderingOpenGL2)
add_library(drillcal_ui_test_app STATIC ui_test_app.cpp)
target_link_libraries(drillcal_ui_test_app PUBLIC drillcal_ui Qt6::Test)

drillcal_add_test(NAME ui/vtk SOURCES vtk_gl_widget_test.cpp LINK drillcal_ui_test_app ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS test_ui_vtk MODULES ${VTK_LIBRARIES})
# The same tests without Qt::AA_ShareOpenGLContexts, which is how the drillcal app runs.
drillcal_add_test(NAME ui/vtk_unshared SOURCES vtk_gl_widget_test.cpp LINK drillcal_ui_test_app ${VTK_LIBRARIES}
                  ENV DRILLCAL_TEST_GL_SHARING=0)
vtk_module_autoinit(TARGETS test_ui_vtk_unshared MODULES ${VTK_LIBRARIES})
# The scene is the app's demo scene (app/gui/demo_content.h).
drillcal_add_test(NAME ui/scene SOURCES scene_view_test.cpp LINK drillcal_ui_test_app drillcal_gui_demo)
# Selects the offscreen platform without GLX itself (before its QApplication exists).
drillcal_add_test(NAME ui/no_opengl SOURCES no_opengl_test.cpp LINK drillcal_ui_test_app)
drillcal_add_test(NAME ui/camera SOURCES camera_view_test.cpp LINK drillcal_ui_test_app)
drillcal_add_test(NAME ui/plots SOURCES plot_widgets_test.cpp LINK drillcal_ui_test_app)
drillcal_add_test(NAME ui/shell SOURCES main_window_test.cpp LINK drillcal_ui_test_app)
drillcal_add_test(NAME ui/review SOURCES review_test.cpp review_fixture.cpp review_cycle_time_test.cpp LINK drillcal_ui_test_app)
# The review and the settings in German (translations/ui_review_de.ts, ui_main_de.ts).
drillcal_add_test(NAME ui/review_german SOURCES review_german_test.cpp LINK drillcal_ui_test_app)
# The review reading the plant library and the background publisher, on a real PostgreSQL server.
drillcal_add_test(NAME ui/review_plant SOURCES review_plant_test.cpp
  LINK drillcal_ui_test_app drillcal_plant_testserver drillcal_session_testdata TIMEOUT 300)
drillcal_add_test(NAME ui/head_check_view SOURCES head_check_view_test.cpp LINK drillcal_ui_test_app)
if(TARGET drillcal)
  drillcal_add_test(NAME ui/app SOURCES app_gui_test.cpp LINK drillcal_ui_test_app)
  add_dependencies(test_ui_app drillcal)
  # The whole sample session in the pseudo language and in German (docs/TRANSLATION.md).
  drillcal_add_test(NAME ui/translation SOURCES translation_test.cpp LINK Qt6::Core TIMEOUT 600)
  add_dependencies(test_ui_translation drillcal)
endif()
# The operator wizard on the virtual cell (end to end, failure paths, kill and resume).
add_library(drillcal_wizard_test_util STATIC wizard_test_util.cpp layout_check.cpp)
target_link_libraries(drillcal_wizard_test_util PUBLIC drillcal_ui_test_app drillcal_wizard)
drillcal_add_test(NAME ui/wizard SOURCES wizard_e2e_test.cpp LINK drillcal_wizard_test_util)
add_executable(wizard_session_helper wizard_session_helper.cpp)
target_link_libraries(wizard_session_helper PRIVATE drillcal_wizard_test_util)
target_include_directories(wizard_session_helper PRIVATE ${PROJECT_SOURCE_DIR})
drillcal_add_test(NAME ui/wizard_resume SOURCES wizard_resume_test.cpp LINK drillcal_wizard_test_util)
target_compile_definitions(test_ui_wizard_resume PRIVATE WIZARD_HELPER="$<TARGET_FILE:wizard_session_helper>")
add_dependencies(test_ui_wizard_resume wizard_session_helper)
# Step 4 recovery: re-measure one datum hole, exclude and include another (base page buttons).
drillcal_add_test(NAME ui/wizard_hole_edit SOURCES wizard_hole_edit_test.cpp LINK drillcal_wizard_test_util)
# The wizard's own messages in German (ui/wizard/worker_text.h).
drillcal_add_test(NAME ui/wizard_text SOURCES wizard_text_test.cpp LINK drillcal_wizard_test_util)
# Compensation zones (issue 15 item 6): step 4 zone by zone on the long part, the zone overview,
# "Write every zone" read back from the virtual robot, the zones setting.
drillcal_add_test(NAME ui/wizard_zones SOURCES wizard_zones_test.cpp LINK drillcal_wizard_test_util)
# Step 4's plan panel: the predicted error of the measurement plan before measuring.
drillcal_add_test(NAME ui/base_plan SOURCES base_plan_panel_test.cpp LINK drillcal_wizard_test_util)
# The live view: the camera streams between steps, the live hole detector, the stream stops for a step.
drillcal_add_test(NAME ui/live_view SOURCES live_view_test.cpp LINK drillcal_wizard_test_util)
# Roles and sign-off: an engineer's sign-in for a red override, the robot write's sign-off (docs/ROLES.md).
drillcal_add_test(NAME ui/wizard_sign_in SOURCES wizard_sign_in_test.cpp LINK drillcal_wizard_test_util)
# Settings > Tolerances: a change needs an engineer's sign-in, logged with the verified name.
drillcal_add_test(NAME ui/settings_sign_in SOURCES settings_sign_in_test.cpp LINK drillcal_wizard_test_util)
# Sign-in against the plant database's users when the settings say so, on a real PostgreSQL server.
drillcal_add_test(NAME ui/sign_in_plant SOURCES sign_in_plant_test.cpp
  LINK drillcal_wizard_test_util drillcal_plant_testserver Qt6::Network TIMEOUT 300)
# Sessions in a row, the confirmed robot write, the frame choice, the way back after a cancel.
drillcal_add_test(NAME ui/wizard_sessions SOURCES wizard_sessions_test.cpp LINK drillcal_wizard_test_util)
# Finish session and write the report (PDF) after the export, read back with poppler's pdftotext.
find_program(DRILLCAL_PDFTOTEXT pdftotext)
drillcal_add_test(NAME ui/wizard_finish SOURCES wizard_finish_test.cpp LINK drillcal_wizard_test_util)
target_compile_definitions(test_ui_wizard_finish PRIVATE DRILLCAL_PDFTOTEXT="${DRILLCAL_PDFTOTEXT}")
# Every screen at 1280x800, 1600x950 and 1920x1080 after a real session: nothing clipped.
drillcal_add_test(NAME ui/layout SOURCES wizard_layout_test.cpp LINK drillcal_wizard_test_util)
# The review step at 1280x800 in the real window, English and German: no sideways or downward
# scrolling, nothing clipped, no elided chart text.
drillcal_add_test(NAME ui/review_layout SOURCES review_layout_test.cpp review_fixture.cpp LINK drillcal_wizard_test_util)
# Motion safety: controller state in the strip, preconditions, a stopped helper, AUT writes, camera size.
drillcal_add_test(NAME ui/wizard_safety SOURCES wizard_safety_test.cpp LINK drillcal_wizard_test_util)
# The wizard publishing to the plant library through the app's wiring, on a real PostgreSQL server.
if(TARGET drillcal_gui_plant)
  drillcal_add_test(NAME ui/wizard_plant SOURCES wizard_plant_test.cpp
    LINK drillcal_wizard_test_util drillcal_gui_plant drillcal_plant_testserver TIMEOUT 600)
endif()
# A GUI session and `drillcal-cli simulate --save` store the same events, options and limits.
if(TARGET drillcal-cli)
  drillcal_add_test(NAME ui/gui_cli_same_session SOURCES gui_cli_same_session_test.cpp LINK drillcal_wizard_test_util)
  target_compile_definitions(test_ui_gui_cli_same_session PRIVATE DRILLCAL_CLI="$<TARGET_FILE:drillcal-cli>")
  add_dependencies(test_ui_gui_cli_same_session drillcal-cli)
endif()
