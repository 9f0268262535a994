#pragma once
// Camera addresses (pure, no Qt):
//   insight://[USER[:PASSWORD]@]HOST[:PORT][?trigger=0]   Cognex In-Sight Native Mode (port 23)
//   aravis://NAME                                          GigE/USB3 Vision camera via Aravis
//                                                          (empty NAME: the first camera found)
//   folder://PATH[?loop=1]                                 replay of an image folder
//                                                          (folder:///abs/path, folder://rel/path)

#include "core/common/result.h"
#include "devices/common/endpoint.h"

#include <string>
#include <string_view>

namespace drillcal::devices {

// Which camera backend a URI selects.
enum class CameraKind { kInSight, kAravis, kFolder };

// A parsed camera URI.
struct CameraUri {
  CameraKind kind = CameraKind::kFolder;
  HostPort endpoint;  // insight
  std::string user = "admin";
  std::string password;  // insight
  bool trigger = true;   // insight: SW8 before each image
  std::string name;      // aravis: device id ("Aravis-GV01", "127.0.0.1", serial); may be empty
  std::string path;      // folder
  bool loop = false;     // folder: start again after the last image
  std::string text;      // the URI as given
};

// Parses a camera URI; errors list the accepted forms.
Result<CameraUri> ParseCameraUri(std::string_view uri);

}  // namespace drillcal::devices
