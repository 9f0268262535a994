#include "ui/test_pattern_source.h"

#include "core/vision/render.h"

#include "i18n/language.h"
#include <QCoreApplication>

#include <chrono>
#include <cmath>

namespace drillcal::ui {
namespace {

struct PatternHole {
  const char* id;
  double x_mm, y_mm;
};
// The paper's plate (section 2.1): P1 at the centre, P5 +x, P4 +y, P2 -x, P3 -y, 10 mm apart.
constexpr PatternHole kHoles[] = {
    {"P1", 0, 0}, {"P2", -10, 0}, {"P3", 0, -10}, {"P4", 0, 10}, {"P5", 10, 0}};
constexpr double kHoleRadiusMm = 1.5;

}  // namespace

TestPatternSource::TestPatternSource(TestPatternOptions options) : options_(options) {}

TestPatternSource::~TestPatternSource() { Stop(); }

QString TestPatternSource::Describe() const {
  return QCoreApplication::translate("TestPatternSource", "test pattern %1x%2 at %3")
      .arg(options_.width)
      .arg(options_.height)
      .arg(options_.rate_hz > 0 ? QStringLiteral("%1 Hz").arg(options_.rate_hz)
                                : QCoreApplication::translate("TestPatternSource", "full speed"));
}

CameraFrame TestPatternSource::RenderFrame(std::uint64_t index, QString* error) const {
  const int n = std::max(1, options_.distinct_images);
  const double phase = 2 * 3.14159265358979 * double(index % n) / n;
  RenderSpec spec;
  spec.width = options_.width;
  spec.height = options_.height;
  spec.background = 190;
  spec.blur_sigma_px = 1.2;
  spec.noise_sigma = options_.noise_sigma;
  spec.seed = 1 + index % n;
  const double cx = (options_.width - 1) / 2.0 + options_.circle_radius_px * std::cos(phase);
  const double cy = (options_.height - 1) / 2.0 + options_.circle_radius_px * std::sin(phase);
  CameraFrame frame;
  for (const PatternHole& h : kHoles) {
    RenderHole rh;
    rh.centre_px = {cx + h.x_mm * options_.px_per_mm, cy + h.y_mm * options_.px_per_mm};
    rh.a_px = rh.b_px = kHoleRadiusMm * options_.px_per_mm;
    rh.grey = 35;
    spec.holes.push_back(rh);
    if (options_.attach_truth_overlays) {
      HoleOverlay o;
      o.centre_px = QPointF(rh.centre_px.x(), rh.centre_px.y());
      o.semi_axes_px = QSizeF(rh.a_px, rh.b_px);
      o.id = QString::fromLatin1(h.id);
      frame.holes.push_back(o);
    }
  }
  auto image = RenderHoleImage(spec);
  if (!image.ok()) {
    if (error) *error = i18n::CoreText(image.error().message);
    frame.holes.clear();
    return frame;
  }
  frame.image = image.value();
  frame.sequence = index;
  return frame;
}

bool TestPatternSource::Start(FrameSink* sink, QString* error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (sink == nullptr) {
    if (error)
      *error = QCoreApplication::translate("TestPatternSource",
                                           "The test pattern needs a place to send its frames.");
    return false;
  }
  if (thread_.joinable()) {
    if (error)
      *error = QCoreApplication::translate("TestPatternSource",
                                           "The test pattern is already running; stop it first.");
    return false;
  }
  if (options_.width < 16 || options_.height < 16 || !(options_.rate_hz >= 0) ||
      !(options_.px_per_mm > 0)) {
    if (error)
      *error = QCoreApplication::translate(
          "TestPatternSource",
          "The test pattern options are invalid (size >= 16 px, rate >= 0, scale > 0).");
    return false;
  }
  thread_ = std::jthread([this, sink](std::stop_token stop) { Run(stop, sink); });
  return true;
}

void TestPatternSource::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!thread_.joinable()) return;
  thread_.request_stop();
  thread_.join();
}

void TestPatternSource::Run(std::stop_token stop, FrameSink* sink) {
  using Clock = std::chrono::steady_clock;
  // Render the cycle up front so the frame rate does not depend on the renderer.
  std::vector<CameraFrame> cycle;
  for (int i = 0; i < std::max(1, options_.distinct_images) && !stop.stop_requested(); ++i) {
    QString error;
    CameraFrame f = RenderFrame(i, &error);
    if (f.image.empty()) {
      sink->PushError(
          QCoreApplication::translate("TestPatternSource", "Test pattern: %1").arg(error));
      return;
    }
    cycle.push_back(std::move(f));
  }
  const auto start = Clock::now();
  const auto period = options_.rate_hz > 0 ? std::chrono::duration<double>(1.0 / options_.rate_hz)
                                           : std::chrono::duration<double>(0);
  for (std::uint64_t i = 0; !stop.stop_requested(); ++i) {
    if (options_.max_frames != 0 && i >= options_.max_frames) return;
    CameraFrame f = cycle[i % cycle.size()];  // shares the pixels; nobody writes them
    f.sequence = i + 1;
    f.timestamp_s = std::chrono::duration<double>(Clock::now() - start).count();
    sink->PushFrame(std::move(f));
    if (period.count() > 0) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(period * double(i + 1));
      while (!stop.stop_requested() && Clock::now() < due)
        std::this_thread::sleep_for(
            std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(10)));
    }
  }
}

}  // namespace drillcal::ui
