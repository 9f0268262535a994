#include "app/gui/demo_content.h"

#include "core/basedetect/base_detection.h"
#include "core/calibration/calibration.h"
#include "core/calibration/plate.h"
#include "core/vision/hole_detector.h"
#include "core/vision/plate_recognition.h"
#include "ui/test_pattern_source.h"

#include "i18n/language.h"

#include <cmath>

namespace drillcal::gui {

ui::SceneContent DemoScene(QString* error) {
  ui::SceneContent c;
  const Rigid3 base_from_workpiece = RigidFromXyzAbc({1200, -200, 300, 90, 0, 0});
  const Eigen::Vector3d in_wp[] = {{0, 0, 0}, {400, 0, 0}, {400, 300, 0}, {0, 300, 0}};
  const Rigid3 truth = RigidFromXyzAbc({1.5, -0.8, 0.4, 0.05, -0.02, 0.03});
  const Eigen::Vector3d err[] = {
      {0.02, -0.01, 0.0}, {-0.015, 0.02, 0.01}, {0.01, 0.01, -0.02}, {-0.02, -0.015, 0.01}};
  for (int i = 0; i < 4; ++i) {
    Hole n;
    n.id = "P" + std::to_string(i + 1);
    n.p_mm = base_from_workpiece * in_wp[i];
    Hole m = n;
    m.p_mm = truth * n.p_mm + err[i];
    if (i == 3) m.role = HoleRole::kCheck;
    c.nominal.push_back(n);
    c.measured.push_back(m);
  }
  c.base_from_workpiece_nominal = base_from_workpiece;
  BaseDetectionOptions opt;
  opt.method = BaseMethod::kLeastSquares;
  auto r = DetectBase(c.nominal, c.measured, opt);
  if (r.ok())
    c.detection = r.value();
  else if (error)
    *error = i18n::CoreText(r.error().message);
  return c;
}

ui::CameraFrame DemoCameraFrame(QString* error) {
  ui::TestPatternOptions opt;
  opt.attach_truth_overlays = false;
  ui::TestPatternSource source(opt);
  ui::CameraFrame frame = source.RenderFrame(1, error);
  if (frame.image.empty()) return frame;
  HoleDetectorOptions det;
  det.polarity = HolePolarity::kDark;
  auto found = DetectHoles(frame.image, det);
  if (!found.ok()) {
    if (error) *error = i18n::CoreText(found.error().message);
    return frame;
  }
  PlateIdentificationOptions idopt;
  idopt.expected_rotation_deg = 0.0;
  auto ids = IdentifyPlateHoles(found->holes, PaperFiveHolePlate(), idopt);
  std::map<int, std::string> id_of;
  if (ids.ok())
    for (const auto& [id, index] : ids->detection_index) id_of[index] = id;
  else if (error)
    *error = i18n::CoreText(ids.error().message);
  for (int i = 0; i < int(found->holes.size()); ++i) {
    const DetectedHole& h = found->holes[static_cast<std::size_t>(i)];
    ui::HoleOverlay o;
    o.centre_px = QPointF(h.centre_px.x(), h.centre_px.y());
    o.semi_axes_px = QSizeF(h.semi_major_px, h.semi_minor_px);
    o.angle_deg = h.angle_deg;
    const auto it = id_of.find(i);
    o.id = it != id_of.end() ? QString::fromStdString(it->second) : QStringLiteral("?");
    o.colour = it != id_of.end() ? QColor(40, 220, 90) : QColor(255, 160, 0);
    frame.holes.push_back(o);
  }
  return frame;
}

DemoLaser DemoLaserCalibration(QString* error) {
  DemoLaser d;
  const double noise_um[] = {1.8, -0.9, 0.3, 2.4, -2.0, -1.1, 0.7};
  for (int i = 0; i < 7; ++i) {
    const double h = 2.0 * i;
    d.heights_mm.push_back(h);
    d.readings_mm.push_back(-1.04 * h + 48.75 + noise_um[i] / 1000.0);
  }
  auto fit = CalibrateLaser(d.heights_mm, d.readings_mm);
  if (fit.ok())
    d.fit = fit.value();
  else if (error)
    *error = i18n::CoreText(fit.error().message);
  return d;
}

std::vector<ui::FrameTrendPoint> DemoTrend() {
  std::vector<ui::FrameTrendPoint> out;
  const QDateTime t0(QDate(2026, 9, 7), QTime(7, 30));
  for (int i = 0; i < 10; ++i) {
    const double s = std::sin(0.9 * i);
    out.push_back({t0.addDays(7 * i),
                   XyzAbc{1.20 + 0.03 * i + 0.02 * s, -0.80 + 0.015 * s, 0.40 - 0.01 * i,
                          0.050 + 0.002 * i, -0.020 + 0.003 * s, 0.030 - 0.001 * i},
                   QStringLiteral("S%1").arg(i + 1)});
  }
  return out;
}

}  // namespace drillcal::gui
