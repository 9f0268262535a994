// drillcal-cli detect: sub-pixel hole detection in one grey image (core/vision, docs/VISION.md).
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "core/vision/hole_detector.h"

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

namespace drillcal::cli {
namespace {

struct Args {
  std::string image;
  double min_radius = HoleDetectorOptions{}.min_radius_px;
  double max_radius = HoleDetectorOptions{}.max_radius_px;
  std::string polarity = "auto";
  std::string roi;
  double min_contrast = HoleDetectorOptions{}.min_contrast_grey;
  double min_axis_ratio = HoleDetectorOptions{}.min_axis_ratio;
  double max_model_error = HoleDetectorOptions{}.max_model_error;
  bool circle = false;
  bool json = false;
};

// "X,Y,W,H" in pixels.
Result<cv::Rect> ParseRoi(const std::string& text) {
  std::stringstream ss(text);
  int v[4];
  char sep;
  for (int i = 0; i < 4; ++i) {
    if (!(ss >> v[i]) || (i < 3 && !(ss >> sep && sep == ','))) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--roi must be X,Y,W,H in pixels, got '" + text + "'");
    }
  }
  if (ss >> sep)
    return MakeError(ErrorCode::kInvalidArgument,
                     "--roi must be X,Y,W,H in pixels, got '" + text + "'");
  if (v[2] <= 0 || v[3] <= 0)
    return MakeError(ErrorCode::kInvalidArgument, "--roi width and height must be positive");
  return cv::Rect(v[0], v[1], v[2], v[3]);
}

Result<cv::Mat> LoadGrey(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return MakeError(ErrorCode::kIo, "cannot read '" + path + "': no such file");
  }
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) {
    return MakeError(
        ErrorCode::kParse,
        "'" + path + "' is not an image this build can decode (PNG, JPEG, TIFF, BMP, PGM)");
  }
  return img;
}

int Run(const Args& a) {
  HoleDetectorOptions o;
  o.min_radius_px = a.min_radius;
  o.max_radius_px = a.max_radius;
  auto pol = ParseHolePolarity(a.polarity);
  if (!pol) return ReportError(pol.error());
  o.polarity = *pol;
  o.min_contrast_grey = a.min_contrast;
  o.min_axis_ratio = a.min_axis_ratio;
  o.max_model_error = a.max_model_error;
  o.fit_ellipse = !a.circle;
  if (!a.roi.empty()) {
    auto roi = ParseRoi(a.roi);
    if (!roi) return ReportError(roi.error());
    o.roi = *roi;
  }
  if (Status st = o.Validate(); !st) return ReportError(st.error());
  auto img = LoadGrey(a.image);
  if (!img) return ReportError(img.error());
  const auto t0 = std::chrono::steady_clock::now();
  auto r = DetectHoles(*img, o);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r) return ReportError(r.error());
  if (a.json) {
    nlohmann::json holes = nlohmann::json::array();
    for (const DetectedHole& h : r->holes) {
      holes.push_back({{"x", h.centre_px.x()},
                       {"y", h.centre_px.y()},
                       {"r", h.radius_px},
                       {"score", h.score},
                       {"sigma", h.sigma_px},
                       {"a", h.semi_major_px},
                       {"b", h.semi_minor_px},
                       {"angle_deg", h.angle_deg},
                       {"contrast", h.contrast_grey},
                       {"polarity", HolePolarityName(h.polarity)}});
    }
    nlohmann::json rejected = nlohmann::json::object();
    for (RejectReason why : kAllRejectReasons) {
      rejected[RejectReasonName(why)] = r->RejectedCount(why);
    }
    PrintJson({{"image", a.image},
               {"width", img->cols},
               {"height", img->rows},
               {"holes", holes},
               {"rejected", rejected},
               {"noise_sigma", r->noise_sigma_grey},
               {"elapsed_ms", elapsed_ms}});
    return kExitOk;
  }
  std::printf("%s: %dx%d, %s in %.1f ms (noise %.2f grey)\n", a.image.c_str(), img->cols, img->rows,
              r->message.c_str(), elapsed_ms, r->noise_sigma_grey);
  if (!r->holes.empty())
    std::printf("%12s %12s %9s %8s %9s\n", "x px", "y px", "r px", "score", "sigma px");
  for (const DetectedHole& h : r->holes) {
    std::printf("%12.4f %12.4f %9.4f %8.5f %9.5f\n", h.centre_px.x(), h.centre_px.y(), h.radius_px,
                h.score, h.sigma_px);
  }
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "detect", "Find circular and elliptical holes in a grey image with sub-pixel centres");
  sub->add_option("IMAGE", args->image,
                  "image file (PNG, JPEG, TIFF, BMP, PGM; colour is converted to grey)")
      ->required();
  sub->add_option("--min-radius", args->min_radius, "smallest hole radius, px")
      ->check(NonNegative("px"))
      ->capture_default_str();
  sub->add_option("--max-radius", args->max_radius, "largest hole radius, px")
      ->check(NonNegative("px"))
      ->capture_default_str();
  sub->add_option("--polarity", args->polarity,
                  "dark holes on a bright plate, bright holes, or auto (both)")
      ->check(CLI::IsMember({"dark", "bright", "auto"}))
      ->capture_default_str();
  sub->add_option("--roi", args->roi,
                  "region of interest X,Y,W,H in pixels (default: whole image)");
  sub->add_option("--min-contrast", args->min_contrast,
                  "smallest grey difference between a hole and the plate around it")
      ->check(NonNegative("grey levels"))
      ->capture_default_str();
  sub->add_option("--min-axis-ratio", args->min_axis_ratio,
                  "smallest minor/major axis ratio of a hole's ellipse, in (0, 1] (an anamorphic "
                  "or half-height frame needs about 0.45, a view tilted by t degrees cos(t))")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  sub->add_option("--max-model-error", args->max_model_error,
                  "largest RMS misfit of a hole's edge beyond the image noise, as a fraction of "
                  "its contrast (higher admits rougher holes)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub->add_flag("--circle", args->circle,
                "refine each hole as a circle (3 parameters) instead of a general ellipse");
  sub->add_flag("--json", args->json,
                "print one JSON object: holes [{x, y, r, score, sigma, ...}] in px (centre of the "
                "top-left pixel "
                "is (0, 0)), elapsed_ms of the detection alone");
  sub->callback([args, &exit_code] { exit_code = Run(*args); });
}

const bool kRegistered = RegisterCommand(30, &Setup);

}  // namespace
}  // namespace drillcal::cli
