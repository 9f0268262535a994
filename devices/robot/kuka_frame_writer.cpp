#include "devices/robot/kuka_frame_writer.h"

#include "devices/robot/krl_value.h"

namespace drillcal::devices {

Result<XyzAbc> KukaFrameWriter::WriteBase(int index, const XyzAbc& base, const std::string& name) {
  if (index < 1 || index > 32)
    return MakeError(ErrorCode::kInvalidArgument, "KUKA bases are BASE_DATA[1] to BASE_DATA[32]");
  auto frame = robot_.WriteBaseData(index, base, timeout_ms_).Wait(timeout_ms_ + 5000);
  if (!frame) return frame.error();
  if (!name.empty()) {
    // KRL CHAR arrays take at most 24 characters in BASE_NAME and no double quotes.
    std::string clean;
    for (char c : name) {
      if (c != '"' && c >= 32 && c < 127) clean += c;
    }
    if (clean.size() > 24) clean.resize(24);
    auto n = robot_
                 .WriteVariable("BASE_NAME[" + std::to_string(index) + ",]", "\"" + clean + "\"",
                                timeout_ms_)
                 .Wait(timeout_ms_ + 5000);
    if (!n) return n.error();
  }
  return *frame;
}

Result<XyzAbc> KukaFrameWriter::ReadBase(int index) {
  if (index < 1 || index > 32)
    return MakeError(ErrorCode::kInvalidArgument, "KUKA bases are BASE_DATA[1] to BASE_DATA[32]");
  const std::string name = "BASE_DATA[" + std::to_string(index) + "]";
  auto text = robot_.ReadVariable(name, timeout_ms_).Wait(timeout_ms_ + 5000);
  if (!text) return text.error();
  auto frame = ParseKrlFrame(*text);
  if (!frame)
    return MakeError(ErrorCode::kDevice, robot_.label() + ": " + name + " reads \"" + *text +
                                             "\", not a FRAME (" + frame.error().message + ")");
  return *frame;
}

}  // namespace drillcal::devices
