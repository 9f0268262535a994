# Export of compensation frames: KUKA, ABB, Fanuc, JSON, CSV writers and parsers, the plausibility
# gate and the robot frame-writer procedure (pure C++; devices/ implements FrameWriter).
drillcal_core_module(
  NAME export
  SOURCES frame_export.cpp kuka_export.cpp abb_export.cpp fanuc_export.cpp json_csv_export.cpp plausibility_gate.cpp frame_writer.cpp zone_export.cpp
  DEPENDS common geometry basedetect codec)
