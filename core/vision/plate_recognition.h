#pragma once

#include "core/calibration/calibration.h"
#include "core/calibration/plate.h"
#include "core/common/result.h"
#include "core/vision/hole_detector.h"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// How detected holes are matched to a plate definition.
struct PlateIdentificationOptions {
  // Rotation of the plate frame in the image (angle from image +x to plate +x, towards image +y,
  // degrees). Needed when the layout is symmetric and the holes all have the same diameter.
  std::optional<double> expected_rotation_deg;
  double rotation_tolerance_deg = 30;        // accepted |rotation - expected|, degrees
  std::optional<double> expected_px_per_mm;  // pixel scale hint; none: any scale in the range below
  double scale_tolerance = 0.25;             // accepted relative deviation from expected_px_per_mm
  double min_px_per_mm = 1, max_px_per_mm = 1000;  // plausible scale range without a hint
  double max_residual_px = 3.0;     // a detected hole matches a plate hole within this, px
  bool use_diameters = true;        // match hole diameters (2 r / scale) to the plate's
  double diameter_tolerance = 0.3;  // accepted relative diameter deviation
  int min_matched = 3;              // fewest identified holes for a result (>= 2)
  // Checks ranges and finite values.
  Status Validate() const;
};

// Which detected hole is which plate hole, and the plate's similarity transform in the image.
struct PlateIdentification {
  PixelHoles holes;                            // plate id -> detected centre, image px
  std::map<std::string, int> detection_index;  // plate id -> index into the detected holes
  // image_from_plate: p_px = px_per_mm * R(rotation_deg) * p_mm + translation_px.
  double px_per_mm = 0;
  double rotation_deg = 0;  // in (-180, 180]
  Eigen::Vector2d translation_px =
      Eigen::Vector2d::Zero();                          // image position of the plate origin, px
  std::map<std::string, Eigen::Vector2d> residuals_px;  // detected - predicted, px
  double rms_px = 0;
  std::vector<std::string> missing_ids;  // plate holes without a detection
  std::vector<int> extra_detections;     // detected holes not on the plate
  int equivalent_assignments = 1;        // assignments that fit equally well (symmetric plates)
  std::vector<std::string> warnings;
  std::string message;
};

// Identifies the plate's holes among `detected` (image px) at any rotation, with extra blobs and
// missing holes tolerated. A symmetric layout of equal holes without a rotation hint is a
// kDegenerateGeometry error naming the equally good rotations.
Result<PlateIdentification> IdentifyPlateHoles(const std::vector<DetectedHole>& detected,
                                               const PlateDefinition& plate,
                                               const PlateIdentificationOptions& options = {});

}  // namespace drillcal
