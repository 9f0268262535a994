#pragma once

#include "ui/frame_source.h"

#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace drillcal::ui {

// What the test pattern shows: the paper's five-hole plate (P1 centre, P2 -x, P3 -y, P4 +y, P5 +x
// at 10 mm, 3 mm holes) rendered by core/vision's image model, circling slowly around the centre.
struct TestPatternOptions {
  int width = 1600, height = 1200;    // image size, px
  double rate_hz = 25;                // frames per second (> 0), or 0 to push as fast as possible
  std::uint64_t max_frames = 0;       // stop after this many frames (0 = until Stop())
  double px_per_mm = 20;              // plate scale, px/mm
  double circle_radius_px = 6;        // radius of the slow circular motion of the plate, px
  int distinct_images = 8;            // images rendered up front and cycled (>= 1)
  double noise_sigma = 2.0;           // image noise, grey levels
  bool attach_truth_overlays = true;  // attach the exact rendered holes to each frame as overlays
};

// A FrameSource that renders a synthetic plate in its own thread (for tests, demos and the
// screenshots; the wizard shows the devices' cameras through the worker's frames instead).
class TestPatternSource : public FrameSource {
 public:
  explicit TestPatternSource(TestPatternOptions options = {});
  ~TestPatternSource() override;

  bool Start(FrameSink* sink, QString* error) override;
  void Stop() override;
  QString Describe() const override;

  // Renders frame `index` of the cycle in the calling thread (also used by Start's thread).
  CameraFrame RenderFrame(std::uint64_t index, QString* error) const;

 private:
  void Run(std::stop_token stop, FrameSink* sink);

  TestPatternOptions options_;
  std::mutex mutex_;  // guards thread_
  std::jthread thread_;
};

}  // namespace drillcal::ui
