# drillcal_report: the session report as a PDF (docs/REPORT.md). What goes in it is plain C++
# (report_content.*, read through core/session and core/quality); its layout needs QtGui
# (QTextDocument, QPdfWriter, QPainter): no widgets, no devices.
find_package(Qt6 REQUIRED COMPONENTS Gui)
drillcal_add_library(
  NAME drillcal_report
  SOURCES report_content.cpp report_graphics.cpp session_report.cpp
  PUBLIC_LINK drillcal_core drillcal_i18n Qt6::Gui)
