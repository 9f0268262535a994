# JSON (nlohmann) form of the core types (core/codec/json_codec.h), shared by sessions, exports,
# the CLI and the GUI. Below core/session and core/export, so neither includes the other.
drillcal_core_module(
  NAME codec
  SOURCES json_codec_util.cpp json_fields.cpp json_codec.cpp
  DEPENDS common geometry calibration model basedetect)
