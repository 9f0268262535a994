#include "devices/camera/camera_uri.h"

namespace drillcal::devices {
namespace {

Error Bad(std::string_view uri, const std::string& why) {
  return MakeError(ErrorCode::kInvalidArgument,
                   "'" + std::string(uri) + "' is not a camera address: " + why +
                       " (use insight://HOST[:PORT], aravis://NAME or folder://PATH)");
}

// Splits "a=1&b=0"; returns false on an unknown key or a bad value.
bool ApplyQuery(std::string_view query, CameraUri& out, std::string& why) {
  while (!query.empty()) {
    const size_t amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
    const size_t eq = item.find('=');
    const std::string key(item.substr(0, eq));
    const std::string value(eq == std::string_view::npos ? "" : item.substr(eq + 1));
    if (value != "0" && value != "1") {
      why = "option '" + key + "' must be 0 or 1";
      return false;
    }
    if (key == "trigger" && out.kind == CameraKind::kInSight) {
      out.trigger = value == "1";
    } else if (key == "loop" && out.kind == CameraKind::kFolder) {
      out.loop = value == "1";
    } else {
      why = "unknown option '" + key + "'";
      return false;
    }
  }
  return true;
}

}  // namespace

Result<CameraUri> ParseCameraUri(std::string_view uri) {
  CameraUri out;
  out.text = std::string(uri);
  const size_t sep = uri.find("://");
  if (sep == std::string_view::npos) return Bad(uri, "the scheme is missing");
  const std::string_view scheme = uri.substr(0, sep);
  std::string_view rest = uri.substr(sep + 3);
  std::string_view query;
  if (const size_t q = rest.find('?'); q != std::string_view::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (scheme == "insight") {
    out.kind = CameraKind::kInSight;
    if (const size_t at = rest.rfind('@'); at != std::string_view::npos) {
      const std::string_view cred = rest.substr(0, at);
      rest = rest.substr(at + 1);
      const size_t colon = cred.find(':');
      out.user = std::string(cred.substr(0, colon));
      if (colon != std::string_view::npos) out.password = std::string(cred.substr(colon + 1));
      if (out.user.empty()) return Bad(uri, "the user name before '@' is empty");
    }
    auto hp = ParseHostPort(rest, 23);
    if (!hp.ok()) return Bad(uri, hp.error().message);
    out.endpoint = *hp;
  } else if (scheme == "aravis") {
    out.kind = CameraKind::kAravis;
    out.name = std::string(rest);
  } else if (scheme == "folder") {
    out.kind = CameraKind::kFolder;
    out.path = std::string(rest);
    if (out.path.empty()) return Bad(uri, "the folder path is empty");
  } else {
    return Bad(uri, "unknown scheme '" + std::string(scheme) + "'");
  }
  std::string why;
  if (!ApplyQuery(query, out, why)) return Bad(uri, why);
  return out;
}

}  // namespace drillcal::devices
