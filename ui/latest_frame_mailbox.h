#pragma once

#include "ui/frame_source.h"

#include <QString>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>

namespace drillcal::ui {

// A FrameSink that keeps only the newest frame (and error) for the GUI thread to collect on its
// own timer: a source may push at any rate, the GUI takes at most one frame per tick.
class LatestFrameMailbox : public FrameSink {
 public:
  // Any thread: replaces the waiting frame (an older one not yet taken is dropped).
  void PushFrame(CameraFrame frame) override;
  // Any thread: keeps the newest error message.
  void PushError(const QString& message) override;
  // The newest frame pushed since the last call, if any.
  std::optional<CameraFrame> TakeNewest();
  // The newest error pushed since the last call, if any.
  std::optional<QString> TakeError();
  // Frames pushed since construction.
  std::uint64_t pushedCount() const { return pushed_.load(); }

 private:
  std::mutex mutex_;
  std::optional<CameraFrame> frame_;
  std::optional<QString> error_;
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace drillcal::ui
