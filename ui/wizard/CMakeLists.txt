# drillcal_wizard: the operator wizard, its controller and worker thread (which owns the devices and
# the session file) and one page per step. The only part of ui/ that links the device layer
# (virtual cell, KUKA/laser/camera clients); the rest of drillcal_ui does not (docs/ARCHITECTURE.md).
if(NOT TARGET drillcal_devices)
  message(FATAL_ERROR "The operator GUI's wizard needs the device layer: configure with "
                      "-DDRILLCAL_BUILD_DEVICES=ON, or without the GUI (-DDRILLCAL_BUILD_GUI=OFF).")
endif()
drillcal_add_library(
  NAME drillcal_wizard
  SOURCES workflow_controller.cpp workflow_worker.cpp workflow_worker_session.cpp worker_io.cpp motion_dialog.cpp
          step_page.cpp setup_picture.cpp page_util.cpp position_page.cpp direction_page.cpp
          laser_page.cpp base_detection_page.cpp export_page.cpp wizard.cpp wizard_finish.cpp write_confirm_dialog.cpp
          test_devices_dialog.cpp live_detector.cpp worker_text.cpp
  PUBLIC_LINK drillcal_ui drillcal_devices
  PRIVATE_LINK drillcal_report)
set_target_properties(drillcal_wizard PROPERTIES AUTOMOC ON)
