// bench_live: frames per second a live view receives from each camera source through the real
// signal path (Camera::StartStream -> frameReady, in a Qt event loop), where the consumer runs
// drillcal's hole detector on every frame and draws the detection overlay into a QImage as the
// camera view does (and, for comparison, only shows the frame); plus the source's own rate,
// dropped frames, and the detection time per frame against cv::HoughCircles on the same frames
// (docs/DEVICES.md, "Live streaming"). Timing is printed, never judged.
//
//   build/bin/bench_live [--seconds S] [--quick] [--folder-fps F] [--aravis-fps F]
//                        [--packet-size BYTES] [--skip aravis,insight,folder] [--save-samples DIR]
//
// Sources: arv-fake-gv-camera-0.8 on 127.0.0.1 at 1600 x 1200 Mono8 (its frame rate set as high
// as it goes), the In-Sight Native Mode simulator (in its own thread, 1600 x 1200 rendered plates)
// and the folder camera at a set rate on the same rendered plates.
#include "core/vision/hole_detector.h"
#include "core/vision/render.h"
#include "devices/camera/camera.h"
#include "devices/camera/folder_camera.h"
#include "devices/camera/insight_camera.h"
#include "devices/sim/insight_server.h"
#ifdef DRILLCAL_HAVE_ARAVIS
#include "devices/camera/aravis_camera.h"
#endif

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <fcntl.h>
#include <malloc.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::devices;

namespace {

using SteadyClock = std::chrono::steady_clock;

std::string g_save_dir;  // --save-samples: where the sampled frames are written (empty: not)

double MsSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Runs the event loop for `ms`.
void Spin(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// The plates the In-Sight simulator and the folder camera show: 1600 x 1200, six holes.
std::vector<cv::Mat> RenderPlates(int count) {
  std::vector<cv::Mat> out;
  for (int i = 0; i < count; ++i) {
    RenderSpec spec;
    spec.width = 1600;
    spec.height = 1200;
    spec.background = 185;
    spec.blur_sigma_px = 1.2;
    spec.noise_sigma = 2.0;
    spec.gradient_fraction = 0.1;
    spec.seed = 100 + static_cast<uint64_t>(i);
    const double dx = 6.0 * i;  // the plate moves a little from frame to frame
    const double centres[][3] = {{400, 300, 30}, {800, 300, 40}, {1200, 300, 30},
                                 {400, 900, 35}, {800, 900, 25}, {1200, 900, 45}};
    for (const auto& c : centres) {
      RenderHole h;
      h.centre_px = {c[0] + dx + 0.37, c[1] + 0.21 * i};
      h.a_px = c[2];
      h.b_px = c[2] * 0.97;
      h.angle_deg = 20;
      h.grey = 40;
      spec.holes.push_back(h);
    }
    auto img = RenderHoleImage(spec);
    if (!img) {
      std::fprintf(stderr, "bench_live: %s\n", img.error().message.c_str());
      std::exit(1);
    }
    out.push_back(*img);
  }
  return out;
}

// The HoughCircles pipeline of bench_vision: Gaussian pre-blur, HOUGH_GRADIENT at full resolution.
size_t RunHough(const cv::Mat& img, const HoleDetectorOptions& o) {
  cv::Mat blurred;
  cv::GaussianBlur(img, blurred, cv::Size(0, 0), 1.5);
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(blurred, circles, cv::HOUGH_GRADIENT, 1.0, 2.0 * o.min_radius_px, 100, 40,
                   static_cast<int>(o.min_radius_px), static_cast<int>(o.max_radius_px));
  return circles.size();
}

// The consumer: what the live view does with every frame it gets.
class LiveViewConsumer {
 public:
  // `detect` false: the view only shows the frame (the transport's rate without detection).
  LiveViewConsumer(HoleDetectorOptions options, bool detect) : options_(options), detect_(detect) {}

  void OnFrame(const CameraFrame& f) {
    const auto t0 = SteadyClock::now();
    Result<HoleDetectionSummary> r = HoleDetectionSummary{};
    if (detect_) r = DetectHoles(f.image, options_);
    // The frame as the camera view paints it (grey to RGB), with hole outlines and centres.
    QImage grey(f.image.data, f.image.cols, f.image.rows, static_cast<qsizetype>(f.image.step),
                QImage::Format_Grayscale8);
    QImage view = grey.convertToFormat(QImage::Format_RGB32);
    if (r.ok()) {
      QPainter p(&view);
      p.setRenderHint(QPainter::Antialiasing);
      p.setPen(QPen(QColor(0, 220, 0), 2));
      for (const DetectedHole& h : r->holes) {
        const QPointF c(h.centre_px.x() + 0.5, h.centre_px.y() + 0.5);
        p.save();
        p.translate(c);
        p.rotate(h.angle_deg);
        p.drawEllipse(QPointF(0, 0), h.semi_major_px, h.semi_minor_px);
        p.restore();
        p.drawLine(c - QPointF(6, 0), c + QPointF(6, 0));
        p.drawLine(c - QPointF(0, 6), c + QPointF(0, 6));
      }
      p.setPen(QPen(QColor(230, 0, 0), 1));
      for (const RejectedCandidate& k : r->rejected)
        p.drawEllipse(QPointF(k.centre_px.x(), k.centre_px.y()), k.radius_px, k.radius_px);
    }
    last_view_ = std::move(view);
    if (!measuring_) return;
    ++frames_;
    if (r.ok()) holes_ += r->holes.size();
    view_ms_.push_back(MsSince(t0));
    // Keep a few frames (about one a second) for the HoughCircles comparison.
    if (samples_.size() < 8 && (samples_.empty() || MsSince(last_sample_) > 900)) {
      samples_.push_back(f.image.clone());
      last_sample_ = SteadyClock::now();
    }
  }

  void StartMeasuring() {
    measuring_ = true;
    last_sample_ = SteadyClock::now();
  }
  void StopMeasuring() { measuring_ = false; }
  uint64_t frames() const { return frames_; }
  double holes_per_frame() const {
    return frames_ > 0 ? static_cast<double>(holes_) / static_cast<double>(frames_) : 0;
  }
  double median_view_ms() const { return Median(view_ms_); }
  const std::vector<cv::Mat>& samples() const { return samples_; }

 private:
  HoleDetectorOptions options_;
  bool detect_ = true;
  bool measuring_ = false;
  uint64_t frames_ = 0;
  uint64_t holes_ = 0;
  std::vector<double> view_ms_;
  std::vector<cv::Mat> samples_;
  SteadyClock::time_point last_sample_;
  QImage last_view_;
};

// One line of the table.
struct Row {
  std::string source;
  std::string size;
  bool detect = true;     // the consumer runs the detector (else: display only)
  std::string note;       // why there are no numbers (or a remark)
  double set_fps = 0;     // the rate the source was set to (0: as fast as it goes)
  double source_fps = 0;  // complete frames the source produced per second
  double view_fps = 0;    // frames the consumer processed per second
  uint64_t dropped = 0;   // in the measuring window
  uint64_t incomplete = 0;
  double holes = 0;     // holes found per frame
  double view_ms = 0;   // median detection + overlay per frame
  double det_ms = 0;    // median detector time on the sample frames
  double hough_ms = 0;  // median HoughCircles time on the same frames
};

// Streams `cam` for 1 s of warm-up + `seconds`, the consumer attached; fills the row.
bool Measure(Camera& cam, double seconds, const HoleDetectorOptions& options, Row& row) {
  LiveViewConsumer consumer(options, row.detect);
  std::optional<std::string> failed;
  QObject::connect(&cam, &Camera::frameReady,
                   [&consumer](const CameraFrame& f) { consumer.OnFrame(f); });
  QObject::connect(&cam, &Camera::streamFailed, [&failed](const Error& e) { failed = e.message; });
  cam.StartStream(0);
  Spin(1000);  // warm-up: connection, login, first buffers
  const StreamStats s0 = cam.streamStats();
  const auto t0 = SteadyClock::now();
  consumer.StartMeasuring();
  Spin(static_cast<int>(seconds * 1000));
  consumer.StopMeasuring();
  const double elapsed_s = MsSince(t0) / 1000.0;
  const StreamStats s1 = cam.streamStats();
  cam.StopStream();
  QObject::disconnect(&cam, nullptr, nullptr, nullptr);
  if (failed) {
    row.note = "stream failed: " + *failed;
    return false;
  }
  if (consumer.frames() == 0) {
    row.note = "no frame delivered";
    return false;
  }
  row.set_fps = s1.source_fps;
  row.source_fps = static_cast<double>(s1.received - s0.received) / elapsed_s;
  row.view_fps = static_cast<double>(consumer.frames()) / elapsed_s;
  row.dropped = s1.dropped - s0.dropped;
  row.incomplete = s1.incomplete - s0.incomplete;
  row.holes = consumer.holes_per_frame();
  row.view_ms = consumer.median_view_ms();
  if (!row.detect) return true;
  // Detector against HoughCircles on the same frames, back to back, 5 runs each per frame.
  std::vector<double> det, hough;
  for (const cv::Mat& img : consumer.samples()) {
    for (int k = 0; k < 5; ++k) {
      auto t = SteadyClock::now();
      (void)DetectHoles(img, options);
      det.push_back(MsSince(t));
      t = SteadyClock::now();
      (void)RunHough(img, options);
      hough.push_back(MsSince(t));
    }
  }
  row.det_ms = Median(det);
  row.hough_ms = Median(hough);
  if (!g_save_dir.empty()) {
    // The sampled frames, for profiling the detector on what the source really sends.
    std::string key;
    for (char ch : row.source) {
      if (ch == ' ' || ch == '(') break;
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    for (size_t i = 0; i < consumer.samples().size(); ++i)
      cv::imwrite(g_save_dir + "/" + key + "_" + std::to_string(i) + ".png", consumer.samples()[i]);
  }
  return true;
}

#ifdef DRILLCAL_HAVE_ARAVIS
// The fake camera binds GVCP port 3956 on 127.0.0.1: one at a time on the machine (the same lock
// as tests/devices/aravis_camera_test.cpp).
class MachineLock {
 public:
  MachineLock() {
    fd_ = ::open("/tmp/drillcal-arv-fake-gv-camera.lock", O_CREAT | O_RDWR, 0666);
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~MachineLock() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }
  MachineLock(const MachineLock&) = delete;
  MachineLock& operator=(const MachineLock&) = delete;

 private:
  int fd_ = -1;
};

void BenchAravis(double seconds, double fps, int packet_size, const HoleDetectorOptions& options,
                 Row& row) {
  row.source = "Aravis fake GigE (arv-fake-gv-camera-0.8)";
  row.size = "1600x1200 Mono8";
  const QString exe = QStandardPaths::findExecutable("arv-fake-gv-camera-0.8");
  if (exe.isEmpty()) {
    row.note = "arv-fake-gv-camera-0.8 not installed";
    return;
  }
  MachineLock lock;
  QProcess fake;
  fake.setProgram(exe);
  fake.setArguments({"-i", "127.0.0.1", "-s", "GV01"});
  fake.setProcessChannelMode(QProcess::MergedChannels);
  fake.start();
  if (!fake.waitForStarted(5000)) {
    row.note = "arv-fake-gv-camera-0.8 did not start";
    return;
  }
  {
    AravisCameraOptions o;
    o.width = 1600;
    o.height = 1200;
    o.frame_rate_hz = fps;  // clamped to the camera's maximum
    o.packet_size = packet_size;
    o.buffer_count = 8;
    AravisCamera cam("127.0.0.1", o);
    bool ready = false;
    for (int attempt = 0; attempt < 15 && !ready; ++attempt) {
      auto info = cam.Describe(1000).Wait(5000);
      ready = info.ok() && info->width == 1600 && info->height == 1200;
      if (info.ok() && !ready) {
        row.note = "the fake camera delivers " + std::to_string(info->width) + "x" +
                   std::to_string(info->height);
        break;
      }
    }
    if (ready) {
      Measure(cam, seconds, options, row);
    } else if (row.note.empty()) {
      row.note = "the fake camera did not answer";
    }
  }
  ::kill(static_cast<pid_t>(fake.processId()), SIGINT);
  if (!fake.waitForFinished(5000)) {
    fake.kill();
    fake.waitForFinished(2000);
  }
}
#endif

void BenchInSight(double seconds, const std::vector<cv::Mat>& plates,
                  const HoleDetectorOptions& options, Row& row) {
  row.source = "In-Sight simulator (Native Mode)";
  row.size = "1600x1200 Mono8";
  // The simulator runs in a thread of its own, as a camera would: the consumer's work does not
  // slow the "camera" down.
  QThread thread;
  thread.start();
  auto* anchor = new QObject;
  anchor->moveToThread(&thread);
  std::unique_ptr<sim::InSightServer> server;
  uint16_t port = 0;
  QMetaObject::invokeMethod(
      anchor,
      [&] {
        server = std::make_unique<sim::InSightServer>();
        auto next = std::make_shared<size_t>(0);
        server->SetImageProvider([&plates, next] { return plates[(*next)++ % plates.size()]; });
        auto p = server->Listen();
        port = p.ok() ? *p : 0;
      },
      Qt::BlockingQueuedConnection);
  if (port == 0) {
    row.note = "the simulator could not listen";
  } else {
    InSightCamera cam(HostPort{"127.0.0.1", port});
    Measure(cam, seconds, options, row);
  }
  QMetaObject::invokeMethod(
      anchor, [&] { server.reset(); }, Qt::BlockingQueuedConnection);
  thread.quit();
  thread.wait();
  delete anchor;
}

void BenchFolder(double seconds, double fps, const std::vector<cv::Mat>& plates,
                 const HoleDetectorOptions& options, Row& row) {
  row.source = "folder camera (PNG files, looping)";
  row.size = "1600x1200 Mono8";
  QTemporaryDir dir;
  if (!dir.isValid()) {
    row.note = "no temporary folder";
    return;
  }
  for (size_t i = 0; i < plates.size(); ++i) {
    const std::string file = dir.path().toStdString() + "/plate_" + std::to_string(i) + ".png";
    if (!cv::imwrite(file, plates[i])) {
      row.note = "cannot write " + file;
      return;
    }
  }
  FolderCameraOptions o;
  o.loop = true;
  o.frame_rate_hz = fps;
  FolderCamera cam(dir.path().toStdString(), o);
  Measure(cam, seconds, options, row);
}

void PrintTable(const std::vector<Row>& rows) {
  std::printf(
      "| source | frames | consumer | source set to | source fps | view fps | dropped | incomplete "
      "| holes/frame | view ms/frame | detector ms | HoughCircles ms | detector / Hough |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    const char* consumer = r.detect ? "detect + overlay" : "display only";
    if (r.view_fps == 0) {
      std::printf("| %s | %s | %s | %s | | | | | | | | | |\n", r.source.c_str(), r.size.c_str(),
                  consumer, r.note.c_str());
      continue;
    }
    char set[48];
    if (r.set_fps > 0) {
      std::snprintf(set, sizeof(set), "%.1f fps", r.set_fps);
    } else {
      std::snprintf(set, sizeof(set), "as fast as the link allows");
    }
    std::printf("| %s | %s | %s | %s | %.1f | %.1f | %llu | %llu | ", r.source.c_str(),
                r.size.c_str(), consumer, set, r.source_fps, r.view_fps,
                static_cast<unsigned long long>(r.dropped),
                static_cast<unsigned long long>(r.incomplete));
    if (r.detect) {
      std::printf("%.1f | %.1f | %.2f | %.2f | %.2f |\n", r.holes, r.view_ms, r.det_ms, r.hough_ms,
                  r.hough_ms > 0 ? r.det_ms / r.hough_ms : 0.0);
    } else {
      std::printf(" | %.1f | | | |\n", r.view_ms);
    }
  }
}

int Usage() {
  std::fprintf(stderr,
               "usage: bench_live [--seconds S] [--quick] [--folder-fps F] [--aravis-fps F] "
               "[--packet-size BYTES] [--skip aravis,insight,folder] [--save-samples DIR]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  double folder_fps = 30;
  double aravis_fps = 1e6;  // as high as the camera goes (clamped to its bounds)
  double packet_size = 0;   // leave the camera's
  std::string skip;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](double& out) {
      if (i + 1 >= argc) return false;
      char* end = nullptr;
      out = std::strtod(argv[++i], &end);
      return end != nullptr && *end == '\0' && out > 0;
    };
    if (a == "--quick") {
      seconds = 2;
    } else if (a == "--seconds") {
      if (!value(seconds)) return Usage();
    } else if (a == "--folder-fps") {
      if (!value(folder_fps)) return Usage();
    } else if (a == "--aravis-fps") {
      if (!value(aravis_fps)) return Usage();
    } else if (a == "--packet-size") {
      if (!value(packet_size)) return Usage();
    } else if (a == "--skip" && i + 1 < argc) {
      skip = argv[++i];
    } else if (a == "--save-samples" && i + 1 < argc) {
      g_save_dir = argv[++i];
    } else {
      return Usage();
    }
  }
  // Large blocks from the heap for both methods: glibc otherwise maps every block over its
  // dynamic threshold anew (page faults on first touch) until a larger one has been freed, so
  // HoughCircles' time depended on which buffers the detector had freed before it (12 ms with
  // this, 22-55 ms without, on the same fake-camera frame). The same as running with
  // GLIBC_TUNABLES=glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // QImage and QPainter paint without a window system: the overlay needs no QGuiApplication.
  QCoreApplication app(argc, argv);
  qRegisterMetaType<CameraFrame>();
  qRegisterMetaType<Error>();
  const HoleDetectorOptions options;  // the defaults suit a 1600 x 1200 plate image
  std::printf(
      "bench_live: %.0f s per source and consumer after 1 s of warm-up, %d cores; the consumer "
      "runs in the camera's thread\n",
      seconds, QThread::idealThreadCount());
  std::printf(
      "source fps: complete frames the source produced per second; view fps: frames the consumer "
      "processed per second;\nview ms/frame: median consumer time per frame; detector / "
      "HoughCircles: median ms on up to 8 frames of the stream, 5 runs each, back to back\n\n");
  std::fflush(stdout);
  const std::vector<cv::Mat> plates = RenderPlates(4);
  std::vector<Row> rows;
  bool ok = true;
  auto wanted = [&](const char* name) { return skip.find(name) == std::string::npos; };
  for (bool detect : {false, true}) {
    if (wanted("aravis")) {
      Row row;
      row.detect = detect;
#ifdef DRILLCAL_HAVE_ARAVIS
      BenchAravis(seconds, aravis_fps, static_cast<int>(packet_size), options, row);
      if (row.view_fps == 0 && row.note.find("not installed") == std::string::npos) ok = false;
#else
      row.source = "Aravis fake GigE (arv-fake-gv-camera-0.8)";
      row.note = "built without Aravis";
#endif
      rows.push_back(row);
    }
    if (wanted("insight")) {
      Row row;
      row.detect = detect;
      BenchInSight(seconds, plates, options, row);
      ok = ok && row.view_fps > 0;
      rows.push_back(row);
    }
    if (wanted("folder")) {
      Row row;
      row.detect = detect;
      BenchFolder(seconds, folder_fps, plates, options, row);
      ok = ok && row.view_fps > 0;
      rows.push_back(row);
    }
  }
#ifdef DRILLCAL_HAVE_ARAVIS
  ShutdownAravis();
#endif
  PrintTable(rows);
  for (const Row& r : rows)
    if (!r.note.empty()) std::printf("note: %s: %s\n", r.source.c_str(), r.note.c_str());
  std::printf(
      "\ndisplay only: the view converts the frame to RGB, no detection (the transport's rate); "
      "detect + overlay: DetectHoles on every frame and its overlay drawn\n");
  if (!ok) {
    std::fprintf(stderr, "bench_live: a source delivered no frame (see the notes above)\n");
    return 1;
  }
  return 0;
}
