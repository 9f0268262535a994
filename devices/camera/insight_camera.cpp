#include "devices/camera/insight_camera.h"

#include "core/common/text.h"
#include "devices/camera/bmp_codec.h"
#include "devices/camera/insight_codec.h"

namespace drillcal::devices {
namespace {

ChannelOptions InSightChannelOptions(const InSightCameraOptions& o) {
  ChannelOptions c;
  c.device = DRILLCAL_TEXT("In-Sight camera");
  c.source = ErrorSource::kCamera;
  c.check_connection = DRILLCAL_TEXT(
      "check the network cable, the camera's IP address and that Native Mode (telnet, port 23) is "
      "enabled");
  c.check_timeout = DRILLCAL_TEXT(
      "check that the camera is online, its job is loaded and its trigger is set to Manual or "
      "Network");
  c.check_garbage =
      DRILLCAL_TEXT("check that the address belongs to an In-Sight camera's Native Mode port");
  c.default_timeout_ms = o.timeout_ms;
  return c;
}

}  // namespace

InSightCamera::InSightCamera(HostPort endpoint, InSightCameraOptions options, QObject* parent)
    : Camera(parent),
      options_(std::move(options)),
      channel_(std::move(endpoint), InSightChannelOptions(options_), this) {
  std::vector<StreamChannel::SetupStep> login;
  login.push_back({"", [](std::string_view b) { return DecodeInSightPrompt(b, "User:"); },
                   "logging in (waiting for the User: prompt)"});
  login.push_back({options_.user + "\r\n",
                   [](std::string_view b) { return DecodeInSightPrompt(b, "Password:"); },
                   "logging in (waiting for the Password: prompt)"});
  login.push_back({options_.password + "\r\n",
                   [](std::string_view b) { return DecodeInSightLoginResult(b); }, "logging in"});
  channel_.SetSessionSetup(std::move(login));
}

Pending<int> InSightCamera::Command(const std::string& command, QDeadlineTimer deadline) {
  std::function<Decoded<int>(std::string_view)> decode = [command](std::string_view b) {
    return DecodeInSightStatus(b, command);
  };
  return channel_.Exchange<int>(EncodeInSightCommand(command), std::move(decode),
                                "sending " + command, deadline);
}

Pending<std::string> InSightCamera::ReadBmp(QDeadlineTimer deadline) {
  auto decoder = std::make_shared<InSightImageDecoder>();
  std::function<Decoded<std::string>(std::string_view)> decode = [decoder](std::string_view b) {
    return decoder->Feed(b);
  };
  return channel_.Exchange<std::string>(EncodeInSightCommand("RB"), std::move(decode),
                                        "reading the image (RB)", deadline);
}

Pending<CameraFrame> InSightCamera::Grab(int timeout_ms) {
  const QDeadlineTimer deadline = channel_.Deadline(timeout_ms);
  const std::string where = label();
  Pending<int> triggered = options_.trigger ? Command("SW8", deadline) : Pending<int>::Ready(1);
  return triggered.AndThen(this, [this, deadline](const int&) { return ReadBmp(deadline); })
      .Map(this, [this, where](const std::string& bmp) { return ToFrame(bmp, where); });
}

Result<CameraFrame> InSightCamera::ToFrame(const std::string& bmp, const std::string& where) {
  auto img = DecodeBmp(bmp);
  if (!img.ok())
    return MakeError(img.error().code,
                     where + ", reading the image (RB): " + img.error().message + ".");
  CameraFrame f;
  f.image = *img;
  f.frame_id = frames_++;
  f.timestamp_ns = HostTimeNs();
  f.source = where;
  return f;
}

void InSightCamera::StartStream(int min_interval_ms) {
  if (streaming()) return;
  if (min_interval_ms > 0) {
    pipelined_ = false;
    Camera::StartStream(min_interval_ms);
    return;
  }
  pipelined_ = true;
  set_streaming(true);
  stats_ = StreamStats{};
  const uint64_t generation = ++generation_;
  // Two grabs in flight: while one image is read, the next trigger already waits in the channel.
  IssueStreamGrab(generation);
  IssueStreamGrab(generation);
}

void InSightCamera::StopStream() {
  if (!pipelined_) {
    Camera::StopStream();
    return;
  }
  set_streaming(false);
  ++generation_;  // the requests still in the channel complete and are ignored
}

void InSightCamera::IssueStreamGrab(uint64_t generation) {
  const QDeadlineTimer deadline = channel_.Deadline(-1);
  const std::string where = label();
  // Both requests are queued now: the channel sends RB right after SW8's reply, and the next
  // grab's SW8 right after this RB.
  Pending<int> triggered = options_.trigger ? Command("SW8", deadline) : Pending<int>::Ready(1);
  Pending<std::string> bmp = ReadBmp(deadline);
  bmp.Then(this, [this, generation, triggered, where](const Result<std::string>& b) {
    if (!streaming() || generation != generation_) return;
    // SW8 was answered before RB (one request at a time), so its result is known here.
    Result<CameraFrame> f = MakeError(ErrorCode::kInternal, "SW8 unanswered before RB");
    if (triggered.done() && !triggered.result().ok()) {
      f = triggered.result().error();
    } else if (!b.ok()) {
      f = b.error();
    } else if (triggered.done()) {
      f = ToFrame(b.value(), where);
    }
    if (!f.ok()) {
      set_streaming(false);
      ++generation_;
      emit streamFailed(f.error());
      return;
    }
    ++stats_.received;
    ++stats_.delivered;
    IssueStreamGrab(generation);  // before the slots run: the link stays busy meanwhile
    emit frameReady(*f);
  });
}

Pending<CameraInfo> InSightCamera::Describe(int timeout_ms) {
  const std::string where = label();
  return ReadBmp(channel_.Deadline(timeout_ms))
      .Map(this, [where](const std::string& bmp) -> Result<CameraInfo> {
        auto info = ReadBmpInfo(bmp);
        if (!info.ok())
          return MakeError(info.error().code, where + ": " + info.error().message + ".");
        CameraInfo out;
        out.width = info->width;
        out.height = info->height;
        out.pixel_format =
            info->bits_per_pixel == 8 ? "Mono8" : (info->bits_per_pixel == 24 ? "BGR8" : "BGRA8");
        out.model = "Cognex In-Sight";
        return out;
      });
}

}  // namespace drillcal::devices
