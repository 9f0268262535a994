#pragma once

#include "core/basedetect/base_detection.h"
#include "core/basedetect/hole.h"
#include "core/geometry/rotation.h"

#include <QImage>
#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QStackedWidget;

namespace drillcal::ui {

class VtkGlWidget;
class SceneActors;

// Everything the 3D view shows; all positions and frames in robot base coordinates, mm.
struct SceneContent {
  HoleList nominal;   // nominal datum holes (drawn grey)
  HoleList measured;  // measured holes (fit: green, check: blue), matched to nominal by id
  // Result of base detection: the compensation frame actual_from_nominal and the residuals;
  // absent before step 4 (then no corrected frame or residual vectors are drawn).
  std::optional<BaseDetectionSummary> detection;
  // The nominal workpiece frame (the robot's BASE) base_from_workpiece; the corrected one is
  // detection->actual_from_nominal * base_from_workpiece.
  std::optional<Rigid3> base_from_workpiece_nominal;
  // A part split into compensation zones: each zone's outline (closed, robot base mm: the hull of
  // its measured datum holes, workflow::ZoneOutline) with its name and base; `current` is the zone
  // whose frame and residuals are drawn.
  struct Zone {
    QString name;
    int base_index = 0;
    std::vector<Eigen::Vector3d> outline;
    bool current = false;
  };
  std::vector<Zone> zones;
};

// Residual magnification that draws the largest residual of `s` at about `target_mm` long,
// rounded down to a power of ten in [1, 1e5].
double SuggestResidualMagnification(const BaseDetectionSummary& s, double target_mm);

// 3D view of the robot base frame, nominal and measured holes with ids, the nominal and the
// corrected workpiece frames and the residual vectors (measured - C * nominal, drawn from
// C * nominal and magnified by a factor shown in the view). Mouse: left rotate, middle or
// shift+left pan, right or wheel zoom. VTK and OpenGL are created only when the view is first
// shown; without OpenGL 3.2 it shows a message instead.
class SceneView : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // Replaces what is shown; picks a residual magnification unless the user chose one.
  void setContent(const SceneContent& content);
  const SceneContent& content() const { return content_; }

  // Residual vectors are drawn `factor` times their length (1 .. 1e5).
  void setResidualMagnification(double factor);
  double residualMagnification() const { return magnification_; }

  // Forces the no-OpenGL message (as if the context probe failed); for tests and the --no-3d
  // option.
  void setOpenGlUnavailable(const QString& message);
  // True once the view shows the no-OpenGL message instead of the 3D scene.
  bool showsUnavailableMessage() const;
  // The message shown in place of the 3D scene (empty while the scene works).
  QString unavailableMessage() const { return unavailable_; }

  // The rendered 3D image in device pixels (null before the view was first shown or without GL).
  QImage renderedImage();

 public slots:
  // Camera looks at all objects from a fixed oblique direction (base Z up).
  void resetView();

 signals:
  // The magnification changed (by the user or setResidualMagnification).
  void residualMagnificationChanged(double factor);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void ensureScene();
  void showUnavailable(const QString& message);
  void rebuild();
  void updateMagnificationLabel();

  SceneContent content_;
  double magnification_ = 1000.0;
  bool user_chose_magnification_ = false;
  QString unavailable_;
  QStackedWidget* stack_ = nullptr;
  QLabel* message_ = nullptr;
  QWidget* scene_page_ = nullptr;
  QComboBox* magnification_box_ = nullptr;
  QWidget* reset_button_ = nullptr;
  QLabel* legend_ = nullptr;
  VtkGlWidget* gl_ = nullptr;
  std::unique_ptr<SceneActors> actors_;
};

}  // namespace drillcal::ui
