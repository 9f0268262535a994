#include "ui/latest_frame_mailbox.h"

#include <utility>

namespace drillcal::ui {

void LatestFrameMailbox::PushFrame(CameraFrame frame) {
  std::optional<CameraFrame> dropped;  // released outside the lock
  {
    std::lock_guard<std::mutex> lock(mutex_);
    dropped = std::exchange(frame_, std::move(frame));
  }
  pushed_.fetch_add(1);
}

void LatestFrameMailbox::PushError(const QString& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  error_ = message;
}

std::optional<CameraFrame> LatestFrameMailbox::TakeNewest() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(frame_, std::nullopt);
}

std::optional<QString> LatestFrameMailbox::TakeError() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(error_, std::nullopt);
}

}  // namespace drillcal::ui
