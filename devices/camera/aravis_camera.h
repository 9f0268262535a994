#pragma once
// GigE Vision / USB3 Vision cameras through Aravis 0.8 (aravis://NAME). The blocking Aravis calls
// run on a worker thread owned by this object; results come back through Pending, and every call
// is resolved at its timeout even if the worker is still blocked. GigE streams use the socket
// receive path (packet socket disabled) with an AUTO socket buffer: on loopback the packet socket
// delivers no frames and the default buffer loses about half the packets. A grab acquires one
// frame in single-frame mode (taken after the call); after an error the camera is reopened on the
// next grab.
//
// Streaming (StartStream) is a continuous acquisition started once: the worker thread pops the
// buffers of a pool of `buffer_count`, converts each complete frame to grey, gives the buffer back
// to the pool at once and puts the frame into a latest-frame mailbox; the camera's QObject thread
// takes it from there and emits frameReady. A frame the consumer has not taken when the next one
// arrives is replaced (counted as dropped): nothing queues up behind a slow consumer. A Grab()
// while streaming is served by the next complete frame taken after the call; Describe() runs
// between two frames. streamFailed names the reason (no complete frame within the timeout, the
// camera stopped answering, an unsupported pixel format). docs/DEVICES.md, "Live streaming".

#include "devices/camera/camera.h"

#include <memory>
#include <string>

namespace drillcal::devices {

// Options of an Aravis camera.
struct AravisCameraOptions {
  int timeout_ms = 3000;              // per call, including opening the camera; streaming: the
                                      // longest gap between complete frames (at least 3 frame
                                      // periods) before streamFailed
  int buffer_count = 8;               // the pool of stream buffers
  double frame_rate_hz = 0;           // AcquisitionFrameRate, set on opening when the camera has
                                      // it (clamped to its bounds); 0 = leave as is
  int width = 0;                      // image region width and height from offset (0, 0), set on
  int height = 0;                     // opening; 0 = leave as is
  int packet_size = 0;                // GigE: GevSCPSPacketSize in bytes; 0 = leave as is
  int poll_ms = 20;                   // streaming: longest wait for a buffer, so StopStream and
                                      // Describe are served within about this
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

  // Continuous acquisition (see the file comment). `min_interval_ms` > 0 delivers at most one
  // frame per interval (the frames in between go back to the pool, not counted as dropped).
  void StartStream(int min_interval_ms = 0) override;
  void StopStream() override;
  // received / delivered / dropped / incomplete / underruns of the stream; source_fps is the
  // camera's AcquisitionFrameRate as read back after opening (0: the camera has none).
  StreamStats streamStats() const override;
  // True while the worker thread runs a continuous acquisition (it ends shortly after StopStream).
  bool acquiring() const;

  // Frames grabbed so far (single grabs and grabs served from the stream), and how often the
  // camera was (re)opened.
  int frames() const;
  int opens() const;

  class Worker;

 private:
  void TakeFromMailbox(uint64_t generation);
  void OnStreamFailed(uint64_t generation, const Error& error);

  std::string device_id_;
  AravisCameraOptions options_;
  uint64_t generation_ = 0;  // of the stream this object delivers (its own thread)
  std::unique_ptr<Worker> worker_;
};

// Releases Aravis' global state; call once at process exit after every AravisCamera is gone.
void ShutdownAravis();

}  // namespace drillcal::devices
