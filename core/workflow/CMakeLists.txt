target_sources(drillcal_core PRIVATE cell_config.cpp step_acceptance.cpp procedure_calibration.cpp procedure_base.cpp
                                     sim_cell_io.cpp session_recording.cpp simulation_report.cpp
                                     session_restore.cpp calibration_session.cpp)
