#include "devices/camera/aravis_camera.h"

// GLib's headers use "signals" as an identifier, which Qt defines as a keyword.
#pragma push_macro("signals")
#undef signals
#include <arv.h>
#pragma pop_macro("signals")

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace drillcal::devices {
namespace {

using Clock = std::chrono::steady_clock;

// `error` said by the camera at `where` ("Aravis camera X, grabbing a frame: ... ."), marked as the
// camera's.
Error CameraError(const std::string& where, const Error& error) {
  return FromDevice(MakeError(error.code, where + ": " + error.message + "."),
                    ErrorSource::kCamera);
}

std::string Take(GError*& error, const std::string& fallback) {
  std::string s = error != nullptr && error->message != nullptr ? error->message : fallback;
  g_clear_error(&error);
  return s;
}

Result<cv::Mat> ToGray(ArvBuffer* buffer) {
  size_t size = 0;
  const auto* data = static_cast<const uint8_t*>(arv_buffer_get_image_data(buffer, &size));
  const int w = arv_buffer_get_image_width(buffer);
  const int h = arv_buffer_get_image_height(buffer);
  const ArvPixelFormat fmt = arv_buffer_get_image_pixel_format(buffer);
  if (data == nullptr || w <= 0 || h <= 0)
    return MakeError(ErrorCode::kDevice, "the camera delivered an empty image");
  const int bits = ARV_PIXEL_FORMAT_BIT_PER_PIXEL(fmt);
  if (size < static_cast<size_t>(w) * h * static_cast<size_t>(bits / 8)) {
    return MakeError(ErrorCode::kDevice,
                     "the camera delivered a truncated image (" + std::to_string(size) + " bytes)");
  }
  const cv::Mat raw8(h, w, CV_8UC1, const_cast<uint8_t*>(data));
  cv::Mat out;
  switch (fmt) {
    case ARV_PIXEL_FORMAT_MONO_8:
      out = raw8.clone();
      break;
    case ARV_PIXEL_FORMAT_MONO_10:
    case ARV_PIXEL_FORMAT_MONO_12:
    case ARV_PIXEL_FORMAT_MONO_16: {
      const cv::Mat raw16(h, w, CV_16UC1, const_cast<uint8_t*>(data));
      const int shift =
          fmt == ARV_PIXEL_FORMAT_MONO_10 ? 2 : (fmt == ARV_PIXEL_FORMAT_MONO_12 ? 4 : 8);
      raw16.convertTo(out, CV_8U, 1.0 / (1 << shift));
      break;
    }
    case ARV_PIXEL_FORMAT_BAYER_RG_8:
      cv::cvtColor(raw8, out, cv::COLOR_BayerBG2GRAY);
      break;
    case ARV_PIXEL_FORMAT_BAYER_BG_8:
      cv::cvtColor(raw8, out, cv::COLOR_BayerRG2GRAY);
      break;
    case ARV_PIXEL_FORMAT_BAYER_GR_8:
      cv::cvtColor(raw8, out, cv::COLOR_BayerGB2GRAY);
      break;
    case ARV_PIXEL_FORMAT_BAYER_GB_8:
      cv::cvtColor(raw8, out, cv::COLOR_BayerGR2GRAY);
      break;
    case ARV_PIXEL_FORMAT_RGB_8_PACKED:
      cv::cvtColor(cv::Mat(h, w, CV_8UC3, const_cast<uint8_t*>(data)), out, cv::COLOR_RGB2GRAY);
      break;
    case ARV_PIXEL_FORMAT_BGR_8_PACKED:
      cv::cvtColor(cv::Mat(h, w, CV_8UC3, const_cast<uint8_t*>(data)), out, cv::COLOR_BGR2GRAY);
      break;
    default: {
      char buf[96];
      std::snprintf(buf, sizeof(buf),
                    "the camera's pixel format 0x%08X is not supported; set PixelFormat to Mono8",
                    fmt);
      return MakeError(ErrorCode::kUnsupported, buf);
    }
  }
  return out;
}

}  // namespace

namespace {

// A Grab() made while streaming, served by the next complete frame received after `after_ns`.
struct StreamWaiter {
  Promise<CameraFrame> promise;
  int64_t after_ns = 0;  // host time of the call (the system clock, as the buffer timestamps)
  Clock::time_point deadline;
  std::string where;   // "Aravis camera X, grabbing a frame"
  std::string source;  // the camera's label
};

}  // namespace

// Owns the Aravis objects; runs tasks one after another on its own thread. A stream is one long
// task that runs the tasks posted meanwhile between two buffers.
class AravisCamera::Worker {
 public:
  // Called on the worker thread: a frame of stream `generation` is waiting in the empty mailbox /
  // the stream failed.
  using FrameWaiting = std::function<void(uint64_t generation)>;
  using StreamFailed = std::function<void(uint64_t generation, const Error& error)>;

  Worker(std::string id, std::string label, AravisCameraOptions options, FrameWaiting frame_waiting,
         StreamFailed stream_failed)
      : id_(std::move(id)),
        label_(std::move(label)),
        options_(options),
        frame_waiting_(std::move(frame_waiting)),
        stream_failed_(std::move(stream_failed)) {
    thread_ = std::thread([this] { Run(); });
  }
  ~Worker() {
    want_ = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
      tasks_.clear();
    }
    cv_.notify_all();
    thread_.join();
    Close();
  }
  // `between_frames`: may run between two buffers of a stream (reads settings only).
  void Post(std::function<void()> task, bool between_frames = false) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back({std::move(task), between_frames});
    }
    cv_.notify_all();
  }

  // Any thread: asks for stream `generation` (ends any earlier one).
  void StartStream(uint64_t generation, int min_interval_ms) {
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      mailbox_.reset();
      want_ = generation;
      received_ = delivered_ = dropped_ = incomplete_ = underruns_ = 0;
    }
    Post([this, generation, min_interval_ms] { StreamLoop(generation, min_interval_ms); });
  }
  // Any thread: no stream is wanted any more; the loop ends within about poll_ms.
  void StopStream() {
    std::lock_guard<std::mutex> lock(stream_mutex_);
    want_ = 0;
    mailbox_.reset();
  }
  // Any thread: a grab served from the stream; false when no stream is wanted.
  bool AddWaiter(StreamWaiter waiter) {
    std::lock_guard<std::mutex> lock(stream_mutex_);
    if (want_ == 0) return false;
    waiters_.push_back(std::move(waiter));
    return true;
  }
  // Any thread: the frame waiting in the mailbox for stream `generation`, if any.
  std::optional<CameraFrame> TakeFrame(uint64_t generation) {
    std::lock_guard<std::mutex> lock(stream_mutex_);
    if (!mailbox_ || mailbox_generation_ != generation) return std::nullopt;
    std::optional<CameraFrame> f = std::exchange(mailbox_, std::nullopt);
    ++delivered_;
    return f;
  }
  StreamStats Stats() const {
    StreamStats s;
    s.received = received_.load();
    s.delivered = delivered_.load();
    s.dropped = dropped_.load();
    s.incomplete = incomplete_.load();
    s.underruns = underruns_.load();
    s.source_fps = frame_rate_.load();
    return s;
  }

  // Worker thread only below.
  Result<CameraFrame> Grab(Clock::time_point deadline) {
    Status open = Open(deadline);
    if (!open.ok()) return open.error();
    // Buffers filled before this call are stale; give them back.
    FlushOutput();
    GError* error = nullptr;
    arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_SINGLE_FRAME, &error);
    if (error != nullptr)
      g_clear_error(&error);  // some cameras only stream continuously; the first frame is used
    arv_camera_start_acquisition(camera_, &error);
    if (error != nullptr) return Fail("cannot start the acquisition (" + Take(error, "") + ")");
    Result<CameraFrame> result = MakeError(ErrorCode::kTimeout, "");
    int incomplete = 0;
    while (true) {
      const auto left =
          std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
      if (left <= 0) {
        result = MakeError(
            ErrorCode::kTimeout,
            "no complete frame before the timeout" +
                (incomplete > 0 ? " (" + std::to_string(incomplete) + " incomplete frames dropped)"
                                : std::string()));
        break;
      }
      ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, static_cast<guint64>(left));
      if (buffer == nullptr) continue;
      if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
        ++incomplete;
        arv_stream_push_buffer(stream_, buffer);
        continue;
      }
      auto gray = ToGray(buffer);
      if (gray.ok()) {
        CameraFrame f;
        f.image = *gray;
        f.frame_id = arv_buffer_get_frame_id(buffer);
        f.timestamp_ns = HostTimeNs();
        result = std::move(f);
      } else {
        result = gray.error();
      }
      arv_stream_push_buffer(stream_, buffer);
      break;
    }
    arv_camera_stop_acquisition(camera_, &error);
    if (error != nullptr) g_clear_error(&error);
    if (!result.ok()) Close();
    if (result.ok()) ++frames_;
    return result;
  }

  Result<CameraInfo> Describe(Clock::time_point deadline) {
    Status open = Open(deadline);
    if (!open.ok()) return open.error();
    GError* error = nullptr;
    CameraInfo info;
    gint x = 0, y = 0;
    arv_camera_get_region(camera_, &x, &y, &info.width, &info.height, &error);
    if (error != nullptr) return Fail("cannot read the image size (" + Take(error, "") + ")");
    const char* fmt = arv_camera_get_pixel_format_as_string(camera_, &error);
    info.pixel_format = fmt != nullptr ? fmt : "unknown";
    if (error != nullptr) g_clear_error(&error);
    auto str = [&](const char* s) { return std::string(s != nullptr ? s : ""); };
    info.model = str(arv_camera_get_vendor_name(camera_, nullptr)) + " " +
                 str(arv_camera_get_model_name(camera_, nullptr)) + " (" +
                 str(arv_camera_get_device_serial_number(camera_, nullptr)) + ")";
    return info;
  }

  std::atomic<int> frames_{0};
  std::atomic<int> opens_{0};
  std::atomic<bool> acquiring_{false};

 private:
  struct Task {
    std::function<void()> fn;
    bool between_frames = false;  // may run inside a StreamLoop (Describe; not grabs, streams)
  };

  void Run() {
    while (true) {
      Task task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return quit_ || !tasks_.empty(); });
        if (quit_) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task.fn();
    }
  }

  // Runs the between-frames tasks at the head of the queue (called between two stream buffers).
  void RunPendingTasks() {
    while (true) {
      Task task;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (quit_ || tasks_.empty() || !tasks_.front().between_frames) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task.fn();
    }
  }

  bool Wanted(uint64_t generation) const { return want_.load() == generation && !Quitting(); }
  bool Quitting() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return quit_;
  }

  // Gives every filled buffer back to the pool.
  void FlushOutput() {
    while (ArvBuffer* stale = arv_stream_try_pop_buffer(stream_))
      arv_stream_push_buffer(stream_, stale);
  }

  uint64_t StreamUnderruns() const {
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream_, &completed, &failures, &underruns);
    return underruns;
  }

  // Continuous acquisition of stream `generation` until it is no longer wanted or fails.
  void StreamLoop(uint64_t generation, int min_interval_ms) {
    if (!Wanted(generation)) return;  // stopped or superseded before it started
    acquiring_ = true;
    std::optional<Error> failure;
    auto fail = [&](ErrorCode code, const std::string& why) { failure = MakeError(code, why); };
    const auto started = Clock::now();
    Status open = Open(started + std::chrono::milliseconds(options_.timeout_ms));
    GError* error = nullptr;
    if (!open.ok()) {
      failure = open.error();
    } else {
      FlushOutput();
      arv_camera_set_acquisition_mode(camera_, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
      if (error != nullptr)
        fail(ErrorCode::kDevice,
             "cannot set the continuous acquisition mode (" + Take(error, "") + ")");
    }
    if (!failure) {
      arv_camera_start_acquisition(camera_, &error);
      if (error != nullptr)
        fail(ErrorCode::kDevice, "cannot start the acquisition (" + Take(error, "") + ")");
    }
    if (!failure) {
      const uint64_t underruns_before = StreamUnderruns();
      const double fps = frame_rate_.load();
      const auto gap = std::chrono::milliseconds(std::max<int64_t>(
          options_.timeout_ms, fps > 0 ? static_cast<int64_t>(std::ceil(3000.0 / fps)) : 0));
      const auto poll_us = static_cast<guint64>(std::max(1, options_.poll_ms)) * 1000;
      const auto min_interval = std::chrono::milliseconds(std::max(0, min_interval_ms));
      auto last_complete = Clock::now();
      std::optional<Clock::time_point> last_delivered;
      while (Wanted(generation)) {
        RunPendingTasks();
        if (control_lost_.load()) {
          fail(ErrorCode::kDevice,
               "lost control of the camera (it stopped answering); check its power and network "
               "cable");
          break;
        }
        ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, poll_us);
        underruns_ = StreamUnderruns() - underruns_before;
        const auto now = Clock::now();
        if (buffer != nullptr && arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
          ++incomplete_;
          arv_stream_push_buffer(stream_, buffer);
          buffer = nullptr;
        }
        if (buffer == nullptr) {
          if (now - last_complete > gap) {
            const auto ms =
                std::chrono::duration_cast<std::chrono::milliseconds>(now - last_complete).count();
            const uint64_t bad = incomplete_.load();
            fail(ErrorCode::kTimeout,
                 "no complete frame for " + std::to_string(ms) + " ms" +
                     (bad > 0 ? " (" + std::to_string(bad) + " incomplete frames dropped)"
                              : std::string()) +
                     "; the camera stopped sending or is gone: check its power, network cable "
                     "and trigger settings");
            break;
          }
          continue;
        }
        const uint64_t system_ns = arv_buffer_get_system_timestamp(buffer);
        const uint64_t frame_id = arv_buffer_get_frame_id(buffer);
        auto gray = ToGray(buffer);
        arv_stream_push_buffer(stream_, buffer);  // back to the pool at once
        if (!gray.ok()) {
          failure = gray.error();
          break;
        }
        last_complete = now;
        ++received_;
        CameraFrame f;
        f.image = *gray;
        f.frame_id = frame_id;
        f.timestamp_ns = HostTimeNs();
        f.source = label_;
        ServeWaiters(f, system_ns);
        if (last_delivered && now - *last_delivered < min_interval) continue;
        last_delivered = now;
        Deliver(generation, std::move(f));
      }
      arv_camera_stop_acquisition(camera_, &error);
      if (error != nullptr) g_clear_error(&error);
      if (!failure) FlushOutput();
    }
    // The grabs still waiting: after a failure they fail with it; after a stop they are served by
    // single-frame grabs.
    std::vector<StreamWaiter> waiters;
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      if (failure && want_.load() == generation) want_ = 0;
      waiters.swap(waiters_);
    }
    acquiring_ = false;
    if (Quitting()) return;  // the camera object goes: the waiting grabs are abandoned
    if (failure) {
      Close();
      const Error e = CameraError(label_ + ", streaming", *failure);
      for (auto& w : waiters) w.promise.Resolve(CameraError(w.where, *failure));
      stream_failed_(generation, e);
      return;
    }
    for (auto& w : waiters) {
      if (w.promise.resolved()) continue;
      Result<CameraFrame> r = Grab(w.deadline);
      if (r.ok()) {
        r->source = w.source;
      } else {
        r = CameraError(w.where, r.error());
      }
      w.promise.Resolve(std::move(r));
    }
  }

  // Resolves the grabs made before this frame was received.
  void ServeWaiters(const CameraFrame& f, uint64_t system_ns) {
    std::vector<StreamWaiter> served;
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      for (auto it = waiters_.begin(); it != waiters_.end();) {
        const bool after = system_ns == 0 || static_cast<int64_t>(system_ns) >= it->after_ns;
        if (after || it->promise.resolved()) {
          served.push_back(std::move(*it));
          it = waiters_.erase(it);
        } else {
          ++it;
        }
      }
    }
    for (auto& w : served) {
      if (w.promise.resolved()) continue;
      CameraFrame copy = f;
      copy.image = f.image.clone();
      copy.source = w.source;
      if (w.promise.Resolve(std::move(copy))) ++frames_;
    }
  }

  // Puts the frame into the latest-frame mailbox (replacing one not yet taken).
  void Deliver(uint64_t generation, CameraFrame f) {
    bool was_empty = false;
    std::optional<CameraFrame> replaced;  // released outside the lock
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      if (want_.load() != generation) return;
      was_empty = !mailbox_.has_value() || mailbox_generation_ != generation;
      if (!was_empty) ++dropped_;
      replaced = std::exchange(mailbox_, std::move(f));
      mailbox_generation_ = generation;
    }
    if (was_empty) frame_waiting_(generation);
  }

  Error Fail(const std::string& why) {
    Close();
    return MakeError(ErrorCode::kDevice, why);
  }

  static void OnControlLost(ArvDevice*, gpointer self) {
    static_cast<Worker*>(self)->control_lost_ = true;
  }

  // Applies the region, packet size and frame rate of the options.
  Status Configure() {
    GError* error = nullptr;
    if (options_.width > 0 || options_.height > 0) {
      gint x = 0, y = 0, w = 0, h = 0;
      arv_camera_get_region(camera_, &x, &y, &w, &h, &error);
      if (error != nullptr) return Fail("cannot read the image region (" + Take(error, "") + ")");
      if (options_.width > 0) w = options_.width;
      if (options_.height > 0) h = options_.height;
      arv_camera_set_region(camera_, 0, 0, w, h, &error);
      if (error != nullptr) {
        return Fail("cannot set the image region to " + std::to_string(w) + " x " +
                    std::to_string(h) + " px (" + Take(error, "") +
                    "); check the sensor size and the width/height increments");
      }
    }
    if (options_.packet_size > 0 && arv_camera_is_gv_device(camera_)) {
      arv_camera_gv_set_packet_size(camera_, options_.packet_size, &error);
      if (error != nullptr) {
        return Fail("cannot set the packet size to " + std::to_string(options_.packet_size) +
                    " bytes (" + Take(error, "") + "); check the network's MTU");
      }
    }
    frame_rate_ = 0;
    const gboolean has_rate = arv_camera_is_frame_rate_available(camera_, &error);
    if (error != nullptr) g_clear_error(&error);
    if (has_rate) {
      if (options_.frame_rate_hz > 0) {
        double lo = 0, hi = 0;
        arv_camera_get_frame_rate_bounds(camera_, &lo, &hi, &error);
        if (error != nullptr) g_clear_error(&error);
        double rate = options_.frame_rate_hz;
        if (hi > 0 && hi >= lo) rate = std::clamp(rate, lo, hi);
        arv_camera_set_frame_rate(camera_, rate, &error);
        if (error != nullptr) {
          return Fail("cannot set the frame rate to " + std::to_string(rate) + " Hz (" +
                      Take(error, "") + ")");
        }
      }
      const double now = arv_camera_get_frame_rate(camera_, &error);
      if (error != nullptr) g_clear_error(&error);
      frame_rate_ = std::isfinite(now) && now > 0 ? now : 0;
    }
    return Ok{};
  }

  Status Open(Clock::time_point deadline) {
    if (camera_ != nullptr) return Ok{};
    if (Clock::now() >= deadline)
      return MakeError(ErrorCode::kTimeout, "no time left to open the camera");
    GError* error = nullptr;
    camera_ = arv_camera_new(id_.empty() ? nullptr : id_.c_str(), &error);
    if (camera_ == nullptr) {
      return MakeError(
          ErrorCode::kDevice,
          "no camera found (" + Take(error, "no such device") +
              "); check the camera name (arv-tool-0.8 lists them), its power and network");
    }
    control_lost_ = false;
    g_signal_connect(arv_camera_get_device(camera_), "control-lost",
                     G_CALLBACK(&Worker::OnControlLost), this);
    if (options_.disable_packet_socket && arv_camera_is_gv_device(camera_)) {
      arv_camera_gv_set_stream_options(camera_, ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
    }
    Status configured = Configure();
    if (!configured.ok()) return configured;
    stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &error);
    if (stream_ == nullptr) {
      Error e = Fail("cannot open the image stream (" + Take(error, "") + ")");
      return e;
    }
    if (options_.auto_socket_buffer && ARV_IS_GV_STREAM(stream_)) {
      g_object_set(stream_, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
    }
    const guint payload = arv_camera_get_payload(camera_, &error);
    if (error != nullptr || payload == 0)
      return Fail("cannot read the payload size (" + Take(error, "0 bytes") + ")");
    for (int i = 0; i < std::max(1, options_.buffer_count); ++i)
      arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
    ++opens_;
    return Ok{};
  }

  void Close() {
    if (camera_ != nullptr)
      g_signal_handlers_disconnect_by_data(arv_camera_get_device(camera_), this);
    if (stream_ != nullptr) g_object_unref(stream_);
    if (camera_ != nullptr) g_object_unref(camera_);
    stream_ = nullptr;
    camera_ = nullptr;
  }

  std::string id_;
  std::string label_;
  AravisCameraOptions options_;
  FrameWaiting frame_waiting_;
  StreamFailed stream_failed_;
  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  std::thread thread_;
  mutable std::mutex mutex_;  // tasks_, quit_
  std::condition_variable cv_;
  std::deque<Task> tasks_;
  bool quit_ = false;

  // Streaming, shared between the threads.
  std::atomic<uint64_t> want_{0};  // generation of the stream wanted; 0: none
  std::mutex stream_mutex_;        // mailbox_, waiters_, changes of want_
  std::optional<CameraFrame> mailbox_;
  uint64_t mailbox_generation_ = 0;
  std::vector<StreamWaiter> waiters_;
  std::atomic<bool> control_lost_{false};
  std::atomic<uint64_t> received_{0}, delivered_{0}, dropped_{0}, incomplete_{0}, underruns_{0};
  std::atomic<double> frame_rate_{0};
};

AravisCamera::AravisCamera(std::string device_id, AravisCameraOptions options, QObject* parent)
    : Camera(parent), device_id_(std::move(device_id)), options_(options) {
  worker_ = std::make_unique<Worker>(
      device_id_, label(), options_,
      [this](uint64_t generation) {
        QMetaObject::invokeMethod(
            this, [this, generation] { TakeFromMailbox(generation); }, Qt::QueuedConnection);
      },
      [this](uint64_t generation, const Error& error) {
        QMetaObject::invokeMethod(
            this, [this, generation, error] { OnStreamFailed(generation, error); },
            Qt::QueuedConnection);
      });
}

// The worker (and with it a running stream) ends before the QObject goes, which discards the
// deliveries it posted.
AravisCamera::~AravisCamera() { worker_.reset(); }

std::string AravisCamera::label() const {
  return "Aravis camera " + (device_id_.empty() ? std::string("(first found)") : device_id_);
}

int AravisCamera::frames() const { return worker_->frames_.load(); }
int AravisCamera::opens() const { return worker_->opens_.load(); }
bool AravisCamera::acquiring() const { return worker_->acquiring_.load(); }
StreamStats AravisCamera::streamStats() const { return worker_->Stats(); }

void AravisCamera::StartStream(int min_interval_ms) {
  if (streaming()) return;
  set_streaming(true);
  worker_->StartStream(++generation_, min_interval_ms);
}

void AravisCamera::StopStream() {
  if (!streaming()) return;
  set_streaming(false);
  ++generation_;
  worker_->StopStream();
}

void AravisCamera::TakeFromMailbox(uint64_t generation) {
  if (!streaming() || generation != generation_) return;
  std::optional<CameraFrame> f = worker_->TakeFrame(generation);
  if (f) emit frameReady(*f);
}

void AravisCamera::OnStreamFailed(uint64_t generation, const Error& error) {
  if (!streaming() || generation != generation_) return;
  set_streaming(false);
  ++generation_;
  emit streamFailed(error);
}

namespace {

// Resolves `promise` with a timeout error after `timeout_ms` unless the device answered first.
template <typename T>
void ArmTimeout(AravisCamera* self, const Promise<T>& promise, const std::string& where,
                int timeout_ms) {
  QTimer::singleShot(timeout_ms, self, [promise, where, timeout_ms] {
    promise.Resolve(FromDevice(
        MakeError(ErrorCode::kTimeout,
                  where + ": no answer within " + std::to_string(timeout_ms) +
                      " ms (camera not found or no frame); check the camera name (arv-tool-0.8 "
                      "lists the cameras it sees), its power, network and trigger settings."),
        ErrorSource::kCamera));
  });
}

}  // namespace

template <typename T, typename F>
static Pending<T> RunOnWorker(AravisCamera* self, AravisCamera::Worker* worker, int timeout_ms,
                              const std::string& what, bool between_frames, F job) {
  Promise<T> promise;
  const std::string where = self->label() + ", " + what;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  worker->Post(
      [promise, job, deadline, where] {
        Result<T> r = job(deadline);
        if (!r.ok()) r = CameraError(where, r.error());
        promise.Resolve(std::move(r));
      },
      between_frames);
  ArmTimeout(self, promise, where, timeout_ms);
  return promise.pending();
}

Pending<CameraFrame> AravisCamera::Grab(int timeout_ms) {
  const int ms = timeout_ms < 0 ? options_.timeout_ms : timeout_ms;
  Worker* w = worker_.get();
  const std::string source = label();
  // While streaming: the next complete frame of the stream received after this call.
  StreamWaiter waiter;
  waiter.after_ns = HostTimeNs();
  waiter.deadline = Clock::now() + std::chrono::milliseconds(ms);
  waiter.where = label() + ", grabbing a frame";
  waiter.source = source;
  Promise<CameraFrame> promise = waiter.promise;
  const std::string where = waiter.where;
  if (w->AddWaiter(std::move(waiter))) {
    ArmTimeout(this, promise, where, ms);
    return promise.pending();
  }
  return RunOnWorker<CameraFrame>(this, w, ms, "grabbing a frame", false,
                                  [w, source](Clock::time_point deadline) {
                                    auto f = w->Grab(deadline);
                                    if (f.ok()) f->source = source;
                                    return f;
                                  });
}

Pending<CameraInfo> AravisCamera::Describe(int timeout_ms) {
  const int ms = timeout_ms < 0 ? options_.timeout_ms : timeout_ms;
  Worker* w = worker_.get();
  return RunOnWorker<CameraInfo>(this, w, ms, "reading the camera settings", true,
                                 [w](Clock::time_point deadline) { return w->Describe(deadline); });
}

void ShutdownAravis() { arv_shutdown(); }

}  // namespace drillcal::devices
