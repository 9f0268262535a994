drillcal_add_test(
    NAME core / workflow SOURCES procedure_test.cpp clearance_path_test.cpp uncertainty_budget_test
                    .cpp step_gates_test.cpp robust_fit_test.cpp LINK drillcal_core TIMEOUT 600)
    drillcal_add_test(NAME core /
                      workflow_session SOURCES calibration_session_test.cpp session_runner_test
                          .cpp open_session_test.cpp step_attempt_test.cpp hole_edit_test.cpp LINK
                              drillcal_core TIMEOUT 600)
        drillcal_add_test(NAME core /
                          workflow_cell_config SOURCES cell_config_file_test.cpp json_positions_test
                              .cpp cell_config_fuzz_test.cpp LINK drillcal_core)
            drillcal_add_test(NAME core /
                              workflow_cell_config_virtual SOURCES cell_config_virtual_test
                                  .cpp physical_cell_test.cpp LINK drillcal_core TIMEOUT 600)
