#include "devices/camera/aravis_camera.h"

// GLib's headers use "signals" as an identifier, which Qt defines as a keyword.
#pragma push_macro("signals")
#undef signals
#include <arv.h>
#pragma pop_macro("signals")

#include <opencv2/imgproc.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace drillcal::devices {
namespace {

using Clock = std::chrono::steady_clock;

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

// Owns the Aravis objects; runs tasks one after another on its own thread.
class AravisCamera::Worker {
 public:
  Worker(std::string id, AravisCameraOptions options) : id_(std::move(id)), options_(options) {
    thread_ = std::thread([this] { Run(); });
  }
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      tasks_.clear();
    }
    cv_.notify_all();
    thread_.join();
    Close();
  }
  void Post(std::function<void()> task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(std::move(task));
    }
    cv_.notify_all();
  }

  // Worker thread only below.
  Result<CameraFrame> Grab(Clock::time_point deadline) {
    Status open = Open(deadline);
    if (!open.ok()) return open.error();
    // Buffers filled before this call are stale; give them back.
    while (ArvBuffer* stale = arv_stream_try_pop_buffer(stream_))
      arv_stream_push_buffer(stream_, stale);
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

 private:
  void Run() {
    while (true) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return stop_ || !tasks_.empty(); });
        if (stop_) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  Error Fail(const std::string& why) {
    Close();
    return MakeError(ErrorCode::kDevice, why);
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
    if (options_.disable_packet_socket && arv_camera_is_gv_device(camera_)) {
      arv_camera_gv_set_stream_options(camera_, ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
    }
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
    if (stream_ != nullptr) g_object_unref(stream_);
    if (camera_ != nullptr) g_object_unref(camera_);
    stream_ = nullptr;
    camera_ = nullptr;
  }

  std::string id_;
  AravisCameraOptions options_;
  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  bool stop_ = false;
};

AravisCamera::AravisCamera(std::string device_id, AravisCameraOptions options, QObject* parent)
    : Camera(parent),
      device_id_(std::move(device_id)),
      options_(options),
      worker_(std::make_unique<Worker>(device_id_, options_)) {}

AravisCamera::~AravisCamera() = default;

std::string AravisCamera::label() const {
  return "Aravis camera " + (device_id_.empty() ? std::string("(first found)") : device_id_);
}

int AravisCamera::frames() const { return worker_->frames_.load(); }
int AravisCamera::opens() const { return worker_->opens_.load(); }

template <typename T, typename F>
static Pending<T> RunOnWorker(AravisCamera* self, AravisCamera::Worker* worker, int timeout_ms,
                              const std::string& what, F job) {
  Promise<T> promise;
  const std::string where = self->label() + ", " + what;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  worker->Post([promise, job, deadline, where] {
    Result<T> r = job(deadline);
    if (!r.ok())
      r = FromDevice(MakeError(r.error().code, where + ": " + r.error().message + "."),
                     ErrorSource::kCamera);
    promise.Resolve(std::move(r));
  });
  QTimer::singleShot(timeout_ms, self, [promise, where, timeout_ms] {
    promise.Resolve(FromDevice(
        MakeError(ErrorCode::kTimeout,
                  where + ": no answer within " + std::to_string(timeout_ms) +
                      " ms (camera not found or no frame); check the camera name (arv-tool-0.8 "
                      "lists the cameras it sees), its power, network and trigger settings."),
        ErrorSource::kCamera));
  });
  return promise.pending();
}

Pending<CameraFrame> AravisCamera::Grab(int timeout_ms) {
  const int ms = timeout_ms < 0 ? options_.timeout_ms : timeout_ms;
  Worker* w = worker_.get();
  const std::string source = label();
  return RunOnWorker<CameraFrame>(this, w, ms, "grabbing a frame",
                                  [w, source](Clock::time_point deadline) {
                                    auto f = w->Grab(deadline);
                                    if (f.ok()) f->source = source;
                                    return f;
                                  });
}

Pending<CameraInfo> AravisCamera::Describe(int timeout_ms) {
  const int ms = timeout_ms < 0 ? options_.timeout_ms : timeout_ms;
  Worker* w = worker_.get();
  return RunOnWorker<CameraInfo>(this, w, ms, "reading the camera settings",
                                 [w](Clock::time_point deadline) { return w->Describe(deadline); });
}

void ShutdownAravis() { arv_shutdown(); }

}  // namespace drillcal::devices
