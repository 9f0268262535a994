#include "devices/camera/camera.h"

#include <QElapsedTimer>

#include <chrono>

namespace drillcal::devices {

int64_t HostTimeNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void Camera::StartStream(int min_interval_ms) {
  min_interval_ms_ = std::max(0, min_interval_ms);
  if (streaming_) return;
  streaming_ = true;
  stats_ = StreamStats{};
  ++stream_generation_;
  GrabNext();
}

void Camera::StopStream() {
  streaming_ = false;
  ++stream_generation_;
}

void Camera::GrabNext() {
  const uint64_t generation = stream_generation_;
  auto started = std::make_shared<QElapsedTimer>();
  started->start();
  Grab().Then(this, [this, generation, started](const Result<CameraFrame>& frame) {
    if (!streaming_ || generation != stream_generation_) return;
    if (!frame.ok()) {
      streaming_ = false;
      emit streamFailed(frame.error());
      return;
    }
    ++stats_.received;
    ++stats_.delivered;
    emit frameReady(*frame);
    const int wait = std::max<int>(0, min_interval_ms_ - static_cast<int>(started->elapsed()));
    QTimer::singleShot(wait, this, [this, generation] {
      if (streaming_ && generation == stream_generation_) GrabNext();
    });
  });
}

}  // namespace drillcal::devices
