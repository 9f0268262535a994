// The live view between steps: the worker streams the camera (Camera::StartStream, not repeated
// single grabs) while no step runs, each frame goes through the live hole detector to the page's
// view, the stream stops for a step (which grabs its own frames) and comes back after it; the live
// detector passes on each frame with the holes found in that very frame and never shows an older
// detection over a step's result.
#include "core/session/session_reader.h"
#include "core/vision/render.h"
#include "core/workflow/session_recording.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/camera_view.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/live_detector.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <catch2/catch.hpp>

#include <mutex>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// Keeps every frame it gets.
struct Collect : FrameSink {
  std::mutex mutex;
  std::vector<CameraFrame> frames;
  std::vector<QString> errors;
  void PushFrame(CameraFrame f) override {
    std::lock_guard lock(mutex);
    frames.push_back(std::move(f));
  }
  void PushError(const QString& m) override {
    std::lock_guard lock(mutex);
    errors.push_back(m);
  }
  std::vector<CameraFrame> Frames() {
    std::lock_guard lock(mutex);
    return frames;
  }
};

// A 640x480 plate with three dark holes of radius 12 px at known centres.
cv::Mat ThreeHoles() {
  RenderSpec spec;
  spec.noise_sigma = 2;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(150.3, 120.7), Eigen::Vector2d(400.1, 200.2),
                                   Eigen::Vector2d(300.6, 380.4)}) {
    RenderHole h;
    h.centre_px = c;
    h.a_px = h.b_px = 12;
    spec.holes.push_back(h);
  }
  auto image = RenderHoleImage(spec);
  REQUIRE(image.ok());
  return *image;
}

CameraFrame Frame(const cv::Mat& image, std::uint64_t sequence,
                  std::vector<HoleOverlay> holes = {}) {
  CameraFrame f;
  f.image = image;
  f.sequence = sequence;
  f.holes = std::move(holes);
  return f;
}

}  // namespace

TEST_CASE("the live detector passes each frame on with the holes found in it") {
  Collect out;
  LiveDetector live(&out);
  HoleDetectorOptions options;
  options.min_radius_px = 5;
  options.max_radius_px = 40;
  live.SetOptions(options);
  const cv::Mat image = ThreeHoles();
  live.PushFrame(Frame(image, 1));
  REQUIRE(live.WaitIdle(10000));
  const auto frames = out.Frames();
  REQUIRE(frames.size() == 1);
  REQUIRE(frames[0].holes.size() == 3);
  // Sorted by y: the hole at (150.3, 120.7) first, each within 0.1 px of its truth.
  CHECK(frames[0].holes[0].centre_px.x() == Approx(150.3).margin(0.1));
  CHECK(frames[0].holes[0].centre_px.y() == Approx(120.7).margin(0.1));
  CHECK(frames[0].holes[0].semi_axes_px.width() == Approx(12).margin(0.5));
  CHECK(frames[0].holes[2].centre_px.y() == Approx(380.4).margin(0.1));
  CHECK(live.stats().detected == 1);
  CHECK(live.stats().last_ms > 0);
}

TEST_CASE("the live detector never shows an older detection over a step result") {
  Collect out;
  LiveDetector live(&out);
  live.SetOptions(HoleDetectorOptions{});
  const cv::Mat image = ThreeHoles();
  // Many raw frames, then a step's result (a frame that carries its holes): the result goes on at
  // once; every raw frame still waiting or being detected is older and never follows it.
  for (std::uint64_t s = 1; s <= 20; ++s) live.PushFrame(Frame(image, s));
  HoleOverlay result_hole;
  result_hole.id = QStringLiteral("P1");
  live.PushFrame(Frame(image, 21, {result_hole}));
  REQUIRE(live.WaitIdle(10000));
  const auto frames = out.Frames();
  REQUIRE(!frames.empty());
  CHECK(frames.back().sequence == 21);
  CHECK(frames.back().holes.size() == 1);
  for (std::size_t i = 1; i < frames.size(); ++i)
    CHECK(frames[i].sequence > frames[i - 1].sequence);
  // Only the newest frame waits: most of the twenty were replaced, none was lost unaccounted.
  const LiveDetectionStats st = live.stats();
  CHECK(st.received == 20);
  CHECK(st.detected + st.failed + st.dropped >= 20);
  CHECK(frames.size() < 21);
}

TEST_CASE("without detector options the live detector passes frames through unchanged") {
  Collect out;
  LiveDetector live(&out);
  live.PushFrame(Frame(ThreeHoles(), 5));
  REQUIRE(live.WaitIdle(5000));
  const auto frames = out.Frames();
  REQUIRE(frames.size() == 1);
  CHECK(frames[0].holes.empty());
  CHECK(live.stats().detected == 0);
}

TEST_CASE("a bad frame reaches the view without holes, not a crash") {
  Collect out;
  LiveDetector live(&out);
  live.SetOptions(HoleDetectorOptions{});
  live.PushFrame(Frame(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0.5)), 1));  // not 8-bit grey
  REQUIRE(live.WaitIdle(5000));
  REQUIRE(out.Frames().size() == 1);
  CHECK(out.Frames()[0].holes.empty());
  CHECK(live.stats().failed == 1);
}

TEST_CASE_METHOD(WizardWindow,
                 "between steps the camera streams into the page's view and a step runs with the "
                 "stream stopped") {
  REQUIRE(wizard.controller().setAutoConfirm(true));
  REQUIRE(StartSession(window, wizard));  // the live view is on by default
  window.goToStep(WizardStep::kPosition);
  CameraView* view = wizard.positionPage()->cameraView();
  REQUIRE(view != nullptr);
  // Streaming at up to the settings' 15 fps: frames keep arriving without any step running.
  REQUIRE(WaitUntil([&] { return view->displayedFrameCount() >= 5; }, 30000));
  const std::uint64_t before = view->displayedSequence();
  REQUIRE(WaitUntil([&] { return view->displayedSequence() >= before + 3; }, 10000));
  // Step 1 with the live view on: the step grabs its own frames and succeeds.
  REQUIRE(ClickAndWait(*wizard.positionPage()));
  // After the step the stream comes back: the next page's view shows new frames.
  window.goToStep(WizardStep::kDirection);
  CameraView* next = wizard.directionPage()->cameraView();
  REQUIRE(next != nullptr);
  REQUIRE(WaitUntil([&] { return next->displayedFrameCount() >= 3; }, 30000));
  // The stream can be turned off: then no frame arrives while idle.
  wizard.controller().setLiveView(false);
  WaitUntil([] { return false; }, 1000);  // a frame already on its way is shown
  const int shown = next->displayedFrameCount();
  WaitUntil([] { return false; }, 1500);
  CHECK(next->displayedFrameCount() == shown);
}

TEST_CASE_METHOD(WizardWindow,
                 "during step 2 the live image shows the spindle and where the step expects the "
                 "plate after each move") {
  REQUIRE(wizard.controller().setAutoConfirm(true));
  REQUIRE(StartSession(window, wizard));
  window.goToStep(WizardStep::kPosition);
  REQUIRE(ClickAndWait(*wizard.positionPage()));
  window.goToStep(WizardStep::kDirection);
  CameraView* view = wizard.directionPage()->cameraView();
  REQUIRE(view != nullptr);
  // Between steps the stream's frames carry no step marks (step 1's are gone).
  REQUIRE(WaitUntil([&] { return view->displayedFrameCount() >= 2; }, 30000));
  CHECK(view->displayedGuides().empty());
  // Every frame the view shows during the step, with the marks it carried.
  std::vector<std::vector<GuideMark>> shown;
  QObject::connect(view, &CameraView::frameDisplayed, view, [&](std::uint64_t) {
    shown.push_back(view->displayedGuides());
    // What the technician sees mid-step (DRILLCAL_UI_TEST_DUMP): one of each.
    const auto& g = view->displayedGuides();
    if (g.size() == 2 && shown.size() % 3 == 0)
      Dump(view->grab().toImage(), ("step2_guides_" + std::to_string(shown.size())).c_str());
  });
  REQUIRE(ClickAndWait(*wizard.directionPage()));
  int spindle = 0, after_move = 0, sighting = 0;
  for (const auto& marks : shown) {
    for (const GuideMark& g : marks) {
      if (g.kind == GuideMark::Kind::kSpindle) ++spindle;
      if (g.kind == GuideMark::Kind::kTarget && g.label.contains("after move")) ++after_move;
      if (g.kind == GuideMark::Kind::kTarget && g.label.contains("spindle hole")) ++sighting;
    }
  }
  INFO("frames shown during step 2: " << shown.size());
  CHECK(spindle >= 1);
  CHECK(after_move >= 1);
  CHECK(sighting >= 1);
  // On the virtual cell the GUI's session keeps the cell's modelled cycle time (what a KR 500
  // would take), not the wall time of this machine, as `simulate` does.
  auto all = session::SessionReader::ReadAll(wizard.controller().sessionPath().toStdString());
  REQUIRE(all.ok());
  const workflow::SessionTimes times = workflow::StoredSessionTimes(all->audit);
  CHECK(times.clock == "modelled");
  REQUIRE(times.steps.count(session::Step::kDirectionCalibration) == 1);
  CHECK(times.steps.at(session::Step::kDirectionCalibration).duration_s > 1.0);
}
