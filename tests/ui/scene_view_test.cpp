#include "ui/scene_view.h"

#include "app/gui/demo_content.h"
#include "core/basedetect/base_detection.h"
#include "core/workflow/zones.h"
#include "tests/ui/ui_test_app.h"
#include "ui/scene_actors.h"
#include "ui/vtk_gl_widget.h"

#include <QImage>
#include <QLabel>
#include <QTest>
#include <QWheelEvent>
#include <catch2/catch.hpp>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

namespace drillcal::ui {
namespace {

QRgb ToRgb(const std::array<double, 3>& c) {
  return qRgb(qRound(c[0] * 255), qRound(c[1] * 255), qRound(c[2] * 255));
}

int CountNear(const QImage& img, QRgb want, int tol) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - qRed(want)) <= tol && std::abs(qGreen(p) - qGreen(want)) <= tol &&
          std::abs(qBlue(p) - qBlue(want)) <= tol)
        ++n;
    }
  return n;
}

// The app's demo scene: four datum holes on a plate 1.2 m in front of the robot, measured through
// a known compensation frame with small per-hole errors, solved by the real DetectBase.
SceneContent MakeContent() {
  QString error;
  SceneContent c = gui::DemoScene(&error);
  INFO(error.toStdString());
  REQUIRE(error.isEmpty());
  REQUIRE(c.detection.has_value());
  return c;
}

// `content` rendered in a 900 x 700 view (kept in `view` while the image is used), dumped as
// `dump` when given.
QImage Render(SceneView& view, const SceneContent& content, const char* dump = nullptr) {
  view.resize(900, 700);
  view.setContent(content);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  test::Pump(100);
  const QImage img = view.renderedImage();
  REQUIRE_FALSE(img.isNull());
  if (dump != nullptr) test::Dump(img, dump);
  return img;
}

TEST_CASE("the 3D view renders holes, frames and residual vectors under xvfb") {
  test::App();
  SceneView view;
  view.resize(900, 700);
  view.setContent(MakeContent());
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  test::Pump(100);
  REQUIRE_FALSE(view.showsUnavailableMessage());
  const QImage img = view.renderedImage();
  REQUIRE_FALSE(img.isNull());
  test::Dump(img, "scene_rendered");
  test::Dump(view.grab().toImage(), "scene_widget");
  const int total = img.width() * img.height();
  const int background = CountNear(img, ToRgb(SceneColours::kBackground), 2);
  INFO("background " << background << " of " << total);
  CHECK(total - background > total / 200);  // something was drawn
  CHECK(background > total * 0.30);         // and it is not a solid fill of another colour
  // Facing the headlight, matte objects show their own colour.
  CHECK(CountNear(img, ToRgb(SceneColours::kMeasuredFit), 10) > 20);
  CHECK(CountNear(img, ToRgb(SceneColours::kMeasuredCheck), 10) > 20);
  CHECK(CountNear(img, ToRgb(SceneColours::kResidual), 10) > 20);
  // The magnification was chosen so the largest residual (~0.03 mm) is drawn visibly.
  CHECK(view.residualMagnification() >= 100);
}

TEST_CASE("a hole excluded from the fit is drawn as excluded, not as a fit or check hole") {
  test::App();
  SceneContent content = MakeContent();
  // Exclude the first measured hole: its residual moves to excluded_residuals as DetectBase
  // stores it.
  REQUIRE_FALSE(content.measured.empty());
  const std::string id = content.measured.front().id;
  BaseDetectionSummary& s = *content.detection;
  auto take = [&](std::vector<HoleResidual>& list) {
    for (auto it = list.begin(); it != list.end(); ++it)
      if (it->id == id) {
        s.excluded_residuals.push_back(*it);
        list.erase(it);
        return;
      }
  };
  take(s.residuals);
  take(s.check_residuals);
  REQUIRE(s.excluded_residuals.size() == 1);
  SceneView view;
  const QImage img = Render(view, content, "scene_excluded");
  CHECK(CountNear(img, ToRgb(SceneColours::kExcluded), 10) > 20);

  // Without the exclusion nothing is drawn in that colour.
  SceneView plain;
  CHECK(CountNear(Render(plain, MakeContent()), ToRgb(SceneColours::kExcluded), 10) == 0);
}

TEST_CASE("the zones of a zoned part are drawn as outlines in their own colours") {
  test::App();
  SceneContent content = MakeContent();
  REQUIRE(content.nominal.size() >= 4);
  // Two zones over the demo's holes: the first three, and the last three.
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t i = 0; i < content.nominal.size(); ++i) {
    if (i < 3) a.push_back(content.nominal[i].p_mm);
    if (i + 3 >= content.nominal.size()) b.push_back(content.nominal[i].p_mm);
  }
  content.zones.push_back({QStringLiteral("A"), 2, workflow::ZoneOutline(a), true});
  content.zones.push_back({QStringLiteral("B"), 3, workflow::ZoneOutline(b), false});
  SceneView view;
  const QImage img = Render(view, content, "scene_zones");
  CHECK(CountNear(img, ToRgb(SceneColours::kZones[0]), 12) > 20);
  CHECK(CountNear(img, ToRgb(SceneColours::kZones[1]), 12) > 20);
  // Without zones neither colour is drawn.
  SceneView plain;
  const QImage none = Render(plain, MakeContent());
  CHECK(CountNear(none, ToRgb(SceneColours::kZones[0]), 12) == 0);
  CHECK(CountNear(none, ToRgb(SceneColours::kZones[1]), 12) == 0);
}

TEST_CASE("changing the residual magnification changes the drawn vectors") {
  test::App();
  SceneView view;
  view.resize(800, 600);
  view.setContent(MakeContent());
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  test::Pump(50);
  view.setResidualMagnification(1);
  test::Pump(50);
  const int small = CountNear(view.renderedImage(), ToRgb(SceneColours::kResidual), 10);
  double seen = 0;
  QObject::connect(&view, &SceneView::residualMagnificationChanged, [&](double f) { seen = f; });
  view.setResidualMagnification(5000);
  test::Pump(50);
  const int large = CountNear(view.renderedImage(), ToRgb(SceneColours::kResidual), 10);
  CHECK(seen == 5000);
  CHECK(large > small + 100);
  // Out-of-range factors are refused, not clamped.
  view.setResidualMagnification(std::nan(""));
  view.setResidualMagnification(0.5);
  view.setResidualMagnification(1e9);
  CHECK(view.residualMagnification() == 5000);
}

TEST_CASE("mouse drag rotates, wheel zooms and Reset view restores the camera") {
  test::App();
  SceneView view;
  view.resize(800, 600);
  view.setContent(MakeContent());
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  test::Pump(50);
  auto* gl = view.findChild<VtkGlWidget*>();
  REQUIRE(gl != nullptr);
  vtkCamera* cam = gl->renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  double p0[3], p1[3], p2[3];
  cam->GetPosition(p0);
  const QPoint c(gl->width() / 2, gl->height() / 2);
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, c);
  for (int i = 1; i <= 10; ++i) QTest::mouseMove(gl, c + QPoint(12 * i, 4 * i));
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, c + QPoint(120, 40));
  test::Pump(30);
  cam->GetPosition(p1);
  const double moved = std::hypot(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
  CHECK(moved > 10.0);  // mm: the camera orbited
  const double d0 = cam->GetDistance();
  QWheelEvent wheel(QPointF(c), gl->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(gl, &wheel);
  CHECK(cam->GetDistance() < d0);  // zoomed in
  view.resetView();
  cam->GetPosition(p2);
  // Back to the default view (labels' bounds depend on the view, so the fit differs slightly).
  CHECK(std::hypot(p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]) < 0.01 * d0);
}

TEST_CASE("suggested magnification draws the largest residual at most the target length") {
  BaseDetectionSummary s;
  s.residuals.push_back({"P1", HoleRole::kFit, {0.03, 0, 0}, 0.03});
  CHECK(SuggestResidualMagnification(s, 75.0) == 2000);  // 0.03 * 2000 = 60 <= 75 < 0.03 * 5000
  s.check_residuals.push_back({"P2", HoleRole::kCheck, {0.3, 0, 0}, 0.3});
  CHECK(SuggestResidualMagnification(s, 75.0) == 200);
  BaseDetectionSummary empty;
  CHECK(SuggestResidualMagnification(empty, 75.0) == 1000);
}

TEST_CASE("the 3D view shows a message instead of a black pane when OpenGL is refused") {
  test::App();
  SceneView view;
  view.setOpenGlUnavailable(QStringLiteral("The 3D view needs OpenGL 3.2 (test)."));
  view.setContent(MakeContent());
  view.resize(600, 400);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  CHECK(view.showsUnavailableMessage());
  CHECK(view.renderedImage().isNull());
  CHECK(view.unavailableMessage().contains("OpenGL 3.2"));
  // The message is really on screen: the grabbed widget is not uniformly one colour.
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "scene_no_opengl");
  CHECK(CountNear(shot, shot.pixel(shot.width() / 2, 5), 0) < shot.width() * shot.height());
}

TEST_CASE("an OpenGL version that cannot exist is reported in plain words") {
  test::App();
  QSurfaceFormat impossible = VtkSurfaceFormat();
  impossible.setVersion(9, 9);
  const QString message = ProbeOpenGl(impossible);
  CHECK_FALSE(message.isEmpty());
  CHECK(message.contains("9.9"));
  CHECK(ProbeOpenGl().isEmpty());  // xvfb + llvmpipe offers 3.2 core
}

}  // namespace
}  // namespace drillcal::ui
