#pragma once
// Sample content for the --screenshots command, the widget gallery and the ui/scene test
// (library drillcal_gui_demo): every number comes from the real core algorithms run on synthetic
// data with known truth (no hard-coded results).

#include "core/calibration/calibration.h"
#include "ui/frame_source.h"
#include "ui/frame_trend_plot.h"
#include "ui/scene_view.h"

#include <QString>

#include <optional>
#include <vector>

namespace drillcal::gui {

// Four datum holes (three fit, one check) of a workpiece 1.2 m from the robot, measured through a
// known compensation frame with small errors and solved by DetectBase (least squares).
ui::SceneContent DemoScene(QString* error);

// One test-pattern image of the paper's plate with the holes found by DetectHoles and identified
// by IdentifyPlateHoles, as overlays with their plate ids.
ui::CameraFrame DemoCameraFrame(QString* error);

// Gauge heights and laser readings (slope -1.04, as in the paper, with 2 um noise) and their fit.
struct DemoLaser {
  std::vector<double> heights_mm, readings_mm;
  std::optional<LaserCalibrationSummary> fit;
};
DemoLaser DemoLaserCalibration(QString* error);

// Ten weekly sessions of one cell whose compensation frame drifts slowly.
std::vector<ui::FrameTrendPoint> DemoTrend();

}  // namespace drillcal::gui
