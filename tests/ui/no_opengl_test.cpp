// Runs on the offscreen platform without GLX (under xvfb-run it would otherwise reach GLX through
// DISPLAY), which has no OpenGL:
// the real detection path must find that out and the 3D view must say so instead of crashing.
#include "tests/ui/ui_test_app.h"
#include "ui/scene_view.h"
#include "ui/vtk_gl_widget.h"

#include <QLabel>
#include <QTest>
#include <catch2/catch.hpp>

namespace drillcal::ui {
namespace {

// The QApplication on a platform without OpenGL; every test case runs in its own process.
QApplication& NoOpenGlApp() {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qputenv("QT_QPA_OFFSCREEN_NO_GLX", "1");
  qunsetenv("DISPLAY");
  return test::App();
}

TEST_CASE("without an OpenGL 3.2 context the 3D view shows why and the widget still works") {
  NoOpenGlApp();
  REQUIRE(QGuiApplication::platformName() == QStringLiteral("offscreen"));
  const QString probe = ProbeOpenGl();
  INFO(probe.toStdString());
  REQUIRE_FALSE(probe.isEmpty());
  SceneView view;
  view.resize(640, 480);
  view.show();
  test::Pump(50);
  CHECK(view.showsUnavailableMessage());
  CHECK(view.unavailableMessage() == probe);
  CHECK(view.renderedImage().isNull());
  // Content and magnification can still be set; nothing crashes and the message stays.
  view.setContent({});
  view.setResidualMagnification(100);
  CHECK(view.residualMagnification() == 100);
  CHECK(view.showsUnavailableMessage());
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "scene_offscreen_no_opengl");
  CHECK_FALSE(shot.isNull());
}

TEST_CASE("DRILLCAL_NO_OPENGL switches the 3D view off with a message") {
  NoOpenGlApp();
  qputenv("DRILLCAL_NO_OPENGL", "1");
  CHECK(ProbeOpenGl().contains("DRILLCAL_NO_OPENGL"));
  qunsetenv("DRILLCAL_NO_OPENGL");
}

}  // namespace
}  // namespace drillcal::ui
