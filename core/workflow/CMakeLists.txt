drillcal_core_module(
  NAME workflow
  SOURCES cell_config.cpp cell_config_json.cpp cell_config_checks.cpp cell_config_file.cpp json_positions.cpp step_acceptance.cpp procedure_calibration.cpp procedure_base_detection.cpp sim_cell_io.cpp physical_cell_io.cpp session_recording.cpp simulation_report.cpp session_restore.cpp calibration_session.cpp session_runner.cpp open_session.cpp step_attempt.cpp hole_review.cpp zones.cpp zone_write.cpp sign_off.cpp live_guidance.cpp head_check.cpp head_check_gate.cpp
  DEPENDS common geometry calibration model basedetect uncertainty vision codec auth session export sim physcell
  PRIVATE_LINK Boost::headers)
