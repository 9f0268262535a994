# The independent cell is tested against OpenCV's calib3d (its projection with distortion and a
# tilted sensor) and against plain geometry; it links only core/physcell, not the solver.
find_package(OpenCV 4 REQUIRED COMPONENTS calib3d)
drillcal_add_test(NAME core/physcell SOURCES physcell_test.cpp physcell_bending_test.cpp
                  LINK drillcal_core_physcell opencv_calib3d)
