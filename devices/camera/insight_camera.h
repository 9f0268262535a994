#pragma once
// Cognex In-Sight camera in Native Mode (telnet, port 23): logs in on every new connection,
// triggers with SW8 (trigger and wait) unless disabled, reads the image with RB and checks its
// CRC-16 before decoding the BMP. Streaming (StartStream(0)) keeps the login and keeps the next
// trigger and image read queued behind the current ones, so the link never idles between frames:
// the frame rate is what the camera and the link allow.

#include "devices/camera/camera.h"
#include "devices/common/endpoint.h"
#include "devices/net/stream_channel.h"

#include <string>

namespace drillcal::devices {

// Options of an In-Sight camera.
struct InSightCameraOptions {
  std::string user = "admin";
  std::string password;   // empty by default on delivery
  bool trigger = true;    // SW8 before each RB (the job's trigger must be Manual/Network)
  int timeout_ms = 5000;  // per grab: login + trigger + image transfer
};

// A Cognex In-Sight camera in Native Mode.
class InSightCamera : public Camera {
  Q_OBJECT

 public:
  InSightCamera(HostPort endpoint, InSightCameraOptions options = {}, QObject* parent = nullptr);

  Pending<CameraFrame> Grab(int timeout_ms = -1) override;
  Pending<CameraInfo> Describe(int timeout_ms = -1) override;
  std::string label() const override { return channel_.label(); }
  StreamChannel& channel() { return channel_; }

  // `min_interval_ms` 0: pipelined as fast as the link allows (two grabs in flight); > 0: one
  // grab at a time, at least that far apart (Camera::StartStream).
  void StartStream(int min_interval_ms = 0) override;
  void StopStream() override;

 private:
  Pending<std::string> ReadBmp(QDeadlineTimer deadline);
  Pending<int> Command(const std::string& command, QDeadlineTimer deadline);
  Result<CameraFrame> ToFrame(const std::string& bmp, const std::string& where);
  void IssueStreamGrab(uint64_t generation);

  // Pipelined streaming.
  bool pipelined_ = false;
  uint64_t generation_ = 0;

  InSightCameraOptions options_;
  StreamChannel channel_;
  uint64_t frames_ = 0;
};

}  // namespace drillcal::devices
