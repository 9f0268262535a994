#pragma once

#include "ui/scene_view.h"

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkProp;
class vtkRenderer;

namespace drillcal::ui {

// RGB colours (0..1) of the 3D view's objects; public so tests can look for them in the image.
struct SceneColours {
  static constexpr std::array<double, 3> kBackground{0.118, 0.141, 0.173};
  static constexpr std::array<double, 3> kMeasuredFit{0.180, 0.800, 0.250};
  static constexpr std::array<double, 3> kMeasuredCheck{0.250, 0.550, 1.000};
  // A hole the technician excluded from the fit (and its residual): muted, so it does not read as
  // a fit or check hole.
  static constexpr std::array<double, 3> kExcluded{0.600, 0.330, 0.600};
  static constexpr std::array<double, 3> kExcludedText{0.880, 0.700, 0.950};
  static constexpr std::array<double, 3> kNominal{0.700, 0.700, 0.700};
  static constexpr std::array<double, 3> kResidual{1.000, 0.450, 0.000};
  static constexpr std::array<double, 3> kAxisX{0.900, 0.200, 0.200};
  static constexpr std::array<double, 3> kAxisY{0.200, 0.850, 0.200};
  static constexpr std::array<double, 3> kAxisZ{0.250, 0.450, 1.000};
  static constexpr std::array<double, 3> kText{0.950, 0.950, 0.950};
  // Compensation zones' outlines, in turn (a fourth zone takes the first colour again).
  static constexpr std::array<std::array<double, 3>, 3> kZones{
      {{0.950, 0.780, 0.200}, {0.300, 0.850, 0.900}, {0.950, 0.450, 0.700}}};
};

// Builds the VTK actors of a SceneContent into one renderer (the VTK half of SceneView).
class SceneActors {
 public:
  explicit SceneActors(vtkRenderer* renderer);
  ~SceneActors();

  // Removes the previous actors and adds those of `content`; residuals drawn `magnification` long.
  // Label offsets are given in logical pixels and scaled by `device_pixel_ratio`.
  void Build(const SceneContent& content, double magnification, double device_pixel_ratio = 1.0);
  // Oblique view (from +X, -Y, +Z towards the objects, base Z up) fitting everything.
  void ResetCamera();

 private:
  void AddSphere(const Eigen::Vector3d& p, double radius, const std::array<double, 3>& rgb,
                 bool wireframe);
  void AddArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width,
                const std::array<double, 3>& rgb, double opacity);
  // `name` (empty: none) is drawn at the origin, offset by the given display pixels.
  void AddFrame(const Rigid3& base_from_frame, double length, double width, double opacity,
                const QString& name, int label_offset_px, int label_offset_x_px = 0);
  // A closed line through `points` (in order), `width` display pixels wide.
  void AddLoop(const std::vector<Eigen::Vector3d>& points, const std::array<double, 3>& rgb,
               double width);
  void AddLabel(const Eigen::Vector3d& p, const QString& text, int font_px,
                const std::array<double, 3>& rgb, int offset_x, int offset_y);

  vtkRenderer* renderer_;
  double dpr_ = 1.0;
  std::vector<vtkSmartPointer<vtkProp>> props_;
};

}  // namespace drillcal::ui
