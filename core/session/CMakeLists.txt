# Sessions: one SQLite file per calibration session (see docs/SESSIONS.md). Uses the plain sqlite3
# C API (SQLite::SQLite3, linked PRIVATE to drillcal_core in core/CMakeLists.txt) rather than
# SQLiteCpp: failures stay Error values without exceptions, and read-only URIs, the backup API
# and extended result codes are used directly.
target_sources(drillcal_core PRIVATE
  sqlite_db.cpp schema.cpp file_util.cpp migration.cpp session_types.cpp session_store.cpp
  session_writer.cpp session_reader.cpp session_check.cpp session_library.cpp session_resolve.cpp
  png_image.cpp json_codec_util.cpp json_codec_basedetect.cpp json_codec_calibration.cpp measurement_kinds.cpp)
