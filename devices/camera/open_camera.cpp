#include "devices/camera/open_camera.h"

#include "devices/camera/folder_camera.h"
#include "devices/camera/insight_camera.h"
#ifdef DRILLCAL_HAVE_ARAVIS
#include "devices/camera/aravis_camera.h"
#endif

namespace drillcal::devices {

Result<std::unique_ptr<Camera>> OpenCamera(const CameraUri& uri, int timeout_ms, QObject* parent) {
  switch (uri.kind) {
    case CameraKind::kInSight: {
      InSightCameraOptions o;
      o.user = uri.user;
      o.password = uri.password;
      o.trigger = uri.trigger;
      if (timeout_ms > 0) o.timeout_ms = timeout_ms;
      return std::unique_ptr<Camera>(std::make_unique<InSightCamera>(uri.endpoint, o, parent));
    }
    case CameraKind::kFolder: {
      FolderCameraOptions o;
      o.loop = uri.loop;
      return std::unique_ptr<Camera>(std::make_unique<FolderCamera>(uri.path, o, parent));
    }
    case CameraKind::kAravis: {
#ifdef DRILLCAL_HAVE_ARAVIS
      AravisCameraOptions o;
      if (timeout_ms > 0) o.timeout_ms = timeout_ms;
      return std::unique_ptr<Camera>(std::make_unique<AravisCamera>(uri.name, o, parent));
#else
      return MakeError(
          ErrorCode::kUnsupported,
          "this drillcal build has no GigE/USB3 Vision support (built without Aravis 0.8)");
#endif
    }
  }
  return MakeError(ErrorCode::kInternal, "unknown camera kind");
}

}  // namespace drillcal::devices
