#pragma once
// GigE Vision / USB3 Vision cameras through Aravis 0.8 (aravis://NAME). The blocking Aravis calls
// run on a worker thread owned by this object; results come back through Pending, and every call
// is resolved at its timeout even if the worker is still blocked. GigE streams use the socket
// receive path (packet socket disabled) with an AUTO socket buffer: on loopback the packet socket
// delivers no frames and the default buffer loses about half the packets. A grab acquires one
// frame in single-frame mode (taken after the call); after an error the camera is reopened on the
// next grab.

#include "devices/camera/camera.h"

#include <memory>
#include <string>

namespace drillcal::devices {

// Options of an Aravis camera.
struct AravisCameraOptions {
  int timeout_ms = 3000;              // per call, including opening the camera
  int buffer_count = 4;               // stream buffers
  bool disable_packet_socket = true;  // GigE: use the socket receive path
  bool auto_socket_buffer = true;     // GigE: size the socket buffer from the payload
};

// A GigE Vision / USB3 Vision camera through Aravis (see the file comment).
class AravisCamera : public Camera {
  Q_OBJECT

 public:
  // `device_id` as Aravis names it ("Aravis-GV01", "127.0.0.1", a serial); empty: the first camera.
  AravisCamera(std::string device_id, AravisCameraOptions options = {}, QObject* parent = nullptr);
  ~AravisCamera() override;

  Pending<CameraFrame> Grab(int timeout_ms = -1) override;
  Pending<CameraInfo> Describe(int timeout_ms = -1) override;
  std::string label() const override;

  // Frames grabbed so far, and how often the camera was (re)opened.
  int frames() const;
  int opens() const;

  class Worker;

 private:
  std::string device_id_;
  AravisCameraOptions options_;
  std::unique_ptr<Worker> worker_;
};

// Releases Aravis' global state; call once at process exit after every AravisCamera is gone.
void ShutdownAravis();

}  // namespace drillcal::devices
