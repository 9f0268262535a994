# The operator wizard: workflow controller (worker thread with the devices and the session file)
# and one page per step. Needs the device layer (virtual cell, KUKA/laser/camera clients).
if(NOT TARGET drillcal_devices)
  message(FATAL_ERROR "The operator GUI's wizard needs the device layer: configure with "
                      "-DDRILLCAL_BUILD_DEVICES=ON, or without the GUI (-DDRILLCAL_BUILD_GUI=OFF).")
endif()
target_sources(drillcal_ui PRIVATE
  workflow_controller.cpp workflow_worker.cpp workflow_worker_session.cpp motion_dialog.cpp step_page.cpp setup_picture.cpp
  page_util.cpp position_page.cpp direction_page.cpp laser_page.cpp base_detection_page.cpp export_page.cpp
  wizard.cpp write_confirm_dialog.cpp test_devices_dialog.cpp)
target_link_libraries(drillcal_ui PUBLIC drillcal_devices)
