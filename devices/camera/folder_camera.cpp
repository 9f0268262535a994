#include "devices/camera/folder_camera.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace drillcal::devices {
namespace {

bool IsImageFile(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const char* kExt[] = {".png", ".bmp", ".tif", ".tiff", ".jpg", ".jpeg", ".pgm", ".pnm"};
  return std::any_of(std::begin(kExt), std::end(kExt), [&](const char* e) { return ext == e; });
}

int64_t SteadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<cv::Mat> ToGray8(const cv::Mat& image, const std::string& what) {
  if (image.empty()) return MakeError(ErrorCode::kIo, what + " is empty or not a readable image");
  cv::Mat depth8;
  switch (image.depth()) {
    case CV_8U:
      depth8 = image;
      break;
    case CV_16U:
      image.convertTo(depth8, CV_8U, 1.0 / 256.0);
      break;
    default:
      return MakeError(ErrorCode::kUnsupported,
                       what + " has an unsupported pixel depth; use 8- or 16-bit images");
  }
  cv::Mat gray;
  switch (depth8.channels()) {
    case 1:
      gray = depth8.clone();
      break;
    case 3:
      cv::cvtColor(depth8, gray, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(depth8, gray, cv::COLOR_BGRA2GRAY);
      break;
    default:
      return MakeError(ErrorCode::kUnsupported,
                       what + " has " + std::to_string(depth8.channels()) + " channels");
  }
  return gray;
}

FolderCamera::FolderCamera(std::string folder, FolderCameraOptions options, QObject* parent)
    : Camera(parent), folder_(std::move(folder)), options_(options) {
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
}

Status FolderCamera::List() {
  if (listed_) return Ok{};
  std::error_code ec;
  if (!std::filesystem::is_directory(folder_, ec)) {
    return MakeError(ErrorCode::kNotFound,
                     label() + ": the folder does not exist or is not a directory; check the path");
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) {
    if (entry.is_regular_file(ec) && IsImageFile(entry.path()))
      files.push_back(entry.path().string());
  }
  if (ec)
    return MakeError(ErrorCode::kIo,
                     label() + ": the folder cannot be read (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    return MakeError(
        ErrorCode::kNotFound,
        label() + ": the folder holds no images (.png .bmp .tif .jpg .pgm); check the path");
  }
  files_ = std::move(files);
  listed_ = true;
  return Ok{};
}

Result<size_t> FolderCamera::ImageCount() {
  Status st = List();
  if (!st.ok()) return st.error();
  return files_.size();
}

Result<CameraFrame> FolderCamera::Load(size_t index) {
  const std::string& file = files_[index];
  const cv::Mat raw = cv::imread(file, cv::IMREAD_UNCHANGED);
  auto gray = ToGray8(raw, label() + ": " + std::filesystem::path(file).filename().string());
  if (!gray.ok()) return gray.error();
  CameraFrame f;
  f.image = *gray;
  f.frame_id = index;
  f.timestamp_ns = HostTimeNs();
  f.source = file;
  return f;
}

Pending<CameraFrame> FolderCamera::Grab(int) {
  Status st = List();
  if (!st.ok()) return Pending<CameraFrame>::Ready(st.error());
  if (next_ >= files_.size()) {
    if (!options_.loop) {
      return Pending<CameraFrame>::Ready(MakeError(
          ErrorCode::kNotFound,
          label() + ": all " + std::to_string(files_.size()) + " images have been replayed"));
    }
    next_ = 0;
  }
  auto frame = Load(next_);
  ++next_;
  return Pending<CameraFrame>::Ready(std::move(frame));
}

Pending<CameraInfo> FolderCamera::Describe(int) {
  Status st = List();
  if (!st.ok()) return Pending<CameraInfo>::Ready(st.error());
  auto frame = Load(std::min(next_, files_.size() - 1));
  if (!frame.ok()) return Pending<CameraInfo>::Ready(frame.error());
  CameraInfo info;
  info.width = frame->image.cols;
  info.height = frame->image.rows;
  info.pixel_format = "Mono8";
  info.model = "image folder (" + std::to_string(files_.size()) + " images)";
  return Pending<CameraInfo>::Ready(info);
}

}  // namespace drillcal::devices

namespace drillcal::devices {

void FolderCamera::StartStream(int min_interval_ms) {
  if (streaming()) return;
  set_streaming(true);
  stats_ = StreamStats{};
  const uint64_t generation = ++generation_;
  if (options_.frame_rate_hz > 0 && std::isfinite(options_.frame_rate_hz)) {
    period_ns_ = static_cast<int64_t>(std::llround(1e9 / options_.frame_rate_hz));
  } else {
    period_ns_ = static_cast<int64_t>(std::max(0, min_interval_ms)) * 1000000;
  }
  stats_.source_fps = period_ns_ > 0 ? 1e9 / static_cast<double>(period_ns_) : 0;
  start_ns_ = SteadyNs();
  next_tick_ = 0;
  timer_.disconnect();
  connect(&timer_, &QTimer::timeout, this, [this, generation] { Tick(generation); });
  timer_.start(0);
}

void FolderCamera::StopStream() {
  set_streaming(false);
  ++generation_;
  timer_.stop();
}

void FolderCamera::Fail(const Error& error) {
  set_streaming(false);
  ++generation_;
  timer_.stop();
  emit streamFailed(error);
}

void FolderCamera::Tick(uint64_t generation) {
  if (!streaming() || generation != generation_) return;
  Status st = List();
  if (!st.ok()) return Fail(st.error());
  if (period_ns_ > 0) {
    // Frame times that passed while the consumer was busy are skipped, with their images.
    const uint64_t due = static_cast<uint64_t>(std::max<int64_t>(0, SteadyNs() - start_ns_)) /
                         static_cast<uint64_t>(period_ns_);
    if (due > next_tick_) {
      const uint64_t missed = due - next_tick_;
      stats_.dropped += missed;
      stats_.received += missed;
      next_tick_ = due;
      if (options_.loop) {
        next_ = (next_ + missed % files_.size()) % files_.size();
      } else {
        next_ = static_cast<size_t>(std::min<uint64_t>(files_.size(), next_ + missed));
      }
    }
  }
  Pending<CameraFrame> grabbed = Grab();
  const Result<CameraFrame>& r = grabbed.result();  // the folder's grab is synchronous
  if (!r.ok()) return Fail(r.error());
  CameraFrame f = r.value();
  f.frame_id = next_tick_;
  ++next_tick_;
  ++stats_.received;
  ++stats_.delivered;
  emit frameReady(f);
  if (!streaming() || generation != generation_) return;  // a slot stopped or restarted it
  int delay_ms = 0;
  if (period_ns_ > 0) {
    const int64_t wait_ns = start_ns_ + static_cast<int64_t>(next_tick_) * period_ns_ - SteadyNs();
    delay_ms = wait_ns > 0 ? static_cast<int>((wait_ns + 999999) / 1000000) : 0;
  }
  timer_.start(delay_ms);
}

}  // namespace drillcal::devices
