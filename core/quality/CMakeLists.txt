# Exports for quality systems: the per-hole CSV and the session result JSON document of a session
# file (docs/SESSIONS.md, docs/session-result.schema.json).
drillcal_core_module(
  NAME quality
  SOURCES quality_export.cpp
  DEPENDS common geometry calibration model basedetect codec session)
