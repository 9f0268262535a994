drillcal_add_test(NAME core/geometry SOURCES rotation_test.cpp pose_test.cpp similarity2d_test.cpp gaussian_radius_test.cpp estimated_scale_test.cpp LINK drillcal_core)
