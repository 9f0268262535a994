#pragma once
// Creates the camera a URI names (see camera_uri.h).

#include "devices/camera/camera.h"
#include "devices/camera/camera_uri.h"

#include <QObject>

#include <memory>

namespace drillcal::devices {

// Creates (but does not yet connect) the camera for `uri`; timeout_ms -1 keeps the backend's
// default per-grab timeout. Aravis URIs fail with kUnsupported in builds without Aravis.
Result<std::unique_ptr<Camera>> OpenCamera(const CameraUri& uri, int timeout_ms = -1,
                                           QObject* parent = nullptr);

}  // namespace drillcal::devices
