// drillcal-cli camera: grab one frame (In-Sight, Aravis GigE/USB3 Vision, image folder) into a PNG.
#ifdef DRILLCAL_HAVE_DEVICES
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "app/cli/device_cli.h"
#include "devices/camera/open_camera.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#ifdef DRILLCAL_HAVE_ARAVIS
#include "devices/camera/aravis_camera.h"
#endif

namespace drillcal::cli {
namespace {

struct CameraArgs {
  std::string uri;
  std::string out;
  int timeout_ms = 5000;
};

int RunWithCamera(const CameraArgs& a, const std::function<int(devices::Camera&)>& body) {
  auto uri = devices::ParseCameraUri(a.uri);
  if (!uri) return ReportError(uri.error());
  const int code = WithEventLoop([&] {
    auto camera = devices::OpenCamera(*uri, a.timeout_ms);
    if (!camera) return ReportDeviceError(camera.error(), ErrorSource::kCamera);
    return body(**camera);
  });
#ifdef DRILLCAL_HAVE_ARAVIS
  if (uri->kind == devices::CameraKind::kAravis) devices::ShutdownAravis();
#endif
  return code;
}

int RunGrab(const CameraArgs& a) {
  return RunWithCamera(a, [&](devices::Camera& cam) {
    auto f = cam.Grab(a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!f) return ReportDeviceError(f.error(), ErrorSource::kCamera);
    bool written = false;
    try {
      written = cv::imwrite(a.out, f->image);
    } catch (const cv::Exception&) {
      written = false;
    }
    if (!written) {
      PrintError("cannot write '" + a.out +
                 "'; check the folder exists, is writable and the name ends in .png");
      return kExitBadInput;
    }
    std::printf("%s: %d x %d, frame %llu, from %s\n", a.out.c_str(), f->image.cols, f->image.rows,
                static_cast<unsigned long long>(f->frame_id), cam.label().c_str());
    return kExitOk;
  });
}

int RunInfo(const CameraArgs& a) {
  return RunWithCamera(a, [&](devices::Camera& cam) {
    auto i = cam.Describe(a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!i) return ReportDeviceError(i.error(), ErrorSource::kCamera);
    std::printf("%s: %d x %d %s, %s\n", cam.label().c_str(), i->width, i->height,
                i->pixel_format.c_str(), i->model.c_str());
    return kExitOk;
  });
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CameraArgs>();
  CLI::App* camera =
      app.add_subcommand("camera", "Cameras: insight://HOST[:PORT], aravis://NAME, folder://PATH");
  camera->require_subcommand(1);
  CLI::App* grab = camera->add_subcommand("grab", "Grab one frame (8-bit grey) into an image file");
  grab->add_option("--camera", args->uri, "camera URI")->required();
  grab->add_option("--out", args->out, "output image, e.g. frame.png")->required();
  grab->add_option("--timeout-ms", args->timeout_ms, "longest wait for the frame, ms")
      ->check(WholeNumberIn(1, 600000, "ms"))
      ->capture_default_str();
  grab->callback([args, &exit_code] { exit_code = RunGrab(*args); });
  CLI::App* info = camera->add_subcommand("info", "Print resolution and pixel format");
  info->add_option("--camera", args->uri, "camera URI")->required();
  info->add_option("--timeout-ms", args->timeout_ms, "longest wait, ms")
      ->check(WholeNumberIn(1, 600000, "ms"))
      ->capture_default_str();
  info->callback([args, &exit_code] { exit_code = RunInfo(*args); });
}

const bool kRegistered = RegisterCommand(54, &Setup);

}  // namespace
}  // namespace drillcal::cli
#endif
