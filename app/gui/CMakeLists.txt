# The demo content (synthetic data solved by the real core algorithms): the app's --screenshots
# and the ui/scene test show the same scene.
drillcal_add_library(NAME drillcal_gui_demo SOURCES demo_content.cpp PUBLIC_LINK drillcal_ui drillcal_core)
# The plant library's background publishing wired to the wizard (the app and ui/wizard_plant).
drillcal_add_library(NAME drillcal_gui_plant SOURCES plant_wiring.cpp PUBLIC_LINK drillcal_wizard drillcal_ui)
# drillcal: the operator application (GUI), with its desktop entry and icon for the .deb.
add_executable(drillcal main.cpp screenshots.cpp wizard_run.cpp)
target_link_libraries(drillcal PRIVATE drillcal_gui_demo drillcal_gui_plant drillcal_wizard drillcal_ui drillcal_core)
if(TARGET drillcal_devices)
  target_link_libraries(drillcal PRIVATE drillcal_devices)
  target_compile_definitions(drillcal PRIVATE DRILLCAL_HAVE_DEVICES=1)
endif()
target_include_directories(drillcal PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
drillcal_set_warnings(drillcal)
install(TARGETS drillcal RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/drillcal.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/drillcal.svg DESTINATION share/icons/hicolor/scalable/apps)
