# The session report (report/): PDF text read back with poppler-utils (pdftotext, pdfinfo). A
# missing poppler-utils makes the tests fail, not skip.
find_program(DRILLCAL_PDFTOTEXT pdftotext)
find_program(DRILLCAL_PDFINFO pdfinfo)
drillcal_add_test(NAME report SOURCES session_report_test.cpp LINK drillcal_report TIMEOUT 300)
target_compile_definitions(test_report PRIVATE DRILLCAL_PDFTOTEXT="${DRILLCAL_PDFTOTEXT}"
                                               DRILLCAL_PDFINFO="${DRILLCAL_PDFINFO}")
add_dependencies(test_report drillcal-cli)
if(TARGET drillcal_ui_test_app)
  # The review's "Report (PDF)..." on the review tests' sessions (the offscreen platform: no
  # OpenGL is drawn, no keyboard focus is needed).
  drillcal_add_test(NAME report/review SOURCES review_report_test.cpp
                    ${PROJECT_SOURCE_DIR}/tests/ui/review_fixture.cpp LINK drillcal_ui_test_app
                    ENV QT_QPA_PLATFORM=offscreen)
  target_compile_definitions(test_report_review PRIVATE DRILLCAL_PDFTOTEXT="${DRILLCAL_PDFTOTEXT}")
endif()
