# drillcal_ui: Qt6 widgets that show what core/ computes and devices/ report (no algorithms).
# VTK: explicit components only, never its Qt module (Debian's is Qt5-only; docs/ARCHITECTURE.md, brief: VTK in Qt6).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Charts Svg Concurrent)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonColor CommonDataModel CommonTransforms
             FiltersSources FiltersCore RenderingCore RenderingOpenGL2 RenderingFreeType
             RenderingAnnotation InteractionStyle)

drillcal_add_library(
  NAME drillcal_ui
  SOURCES vtk_gl_widget.cpp scene_actors.cpp scene_view.cpp image_view_transform.cpp
          latest_frame_mailbox.cpp camera_view.cpp test_pattern_source.cpp
          number_text.cpp chart_style.cpp laser_fit_plot.cpp frame_trend_plot.cpp app_settings.cpp settings_dialog.cpp
          plant_publisher.cpp
          device_status_bar.cpp start_page.cpp main_window.cpp ui_resources.cpp gui_stall_probe.cpp
          visible_text.cpp
          ${PROJECT_SOURCE_DIR}/resources/drillcal.qrc
  # VTK is public: VtkGlWidget hands out its render window and interactor.
  PUBLIC_LINK drillcal_core drillcal_i18n Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts ${VTK_LIBRARIES}
  PRIVATE_LINK Qt6::Concurrent Qt6::Svg)
set_target_properties(drillcal_ui PROPERTIES AUTOMOC ON AUTORCC ON)
# The review's "Report (PDF)..." (report/, QtGui only).
target_link_libraries(drillcal_ui PRIVATE drillcal_report)
vtk_module_autoinit(TARGETS drillcal_ui MODULES ${VTK_LIBRARIES})
# The review screens add their sources to drillcal_ui; the wizard is its own library (wizard/).
foreach(area auth wizard review)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
