#include "ui/camera_view.h"

#include "tests/ui/ui_test_app.h"
#include "ui/image_view_transform.h"
#include "ui/latest_frame_mailbox.h"
#include "ui/test_pattern_source.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace drillcal::ui {
namespace {

using Catch::Matchers::WithinAbs;

CameraFrame BlackFrame(int w, int h, std::uint64_t seq = 1) {
  CameraFrame f;
  f.image = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  f.sequence = seq;
  return f;
}

// The view at 640 x 480 on screen.
void Expose(CameraView& view) {
  view.resize(640, 480);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
}

// Orange (a spindle mark's colour) pixels of `shot` in the widget rectangle x0..x1, y0..y1.
int OrangePixels(const QImage& shot, double x0, double x1, double y0, double y1) {
  const qreal dpr = shot.devicePixelRatio();
  int n = 0;
  for (int y = std::max(0, int(y0 * dpr)); y < std::min(shot.height(), int(y1 * dpr)); ++y)
    for (int x = std::max(0, int(x0 * dpr)); x < std::min(shot.width(), int(x1 * dpr)); ++x) {
      const QColor px(shot.pixel(x, y));
      n += px.red() > 200 && px.green() > 100 && px.blue() < 80;
    }
  return n;
}

TEST_CASE("image <-> widget mapping follows the OpenCV pixel-centre convention") {
  const ImageViewTransform fit = ImageViewTransform::Fit(QSize(1600, 1200), QSizeF(800, 700));
  CHECK(fit.scale == 0.5);
  CHECK(fit.offset == QPointF(0, 50));
  // The top-left pixel's centre (0, 0) is half a pixel inside the image's corner.
  CHECK(fit.WidgetFromImage(QPointF(0, 0)) == QPointF(0.25, 50.25));
  CHECK(fit.WidgetFromImage(QPointF(-0.5, -0.5)) == QPointF(0, 50));
  CHECK(fit.WidgetFromImage(QPointF(1599.5, 1199.5)) == QPointF(800, 650));
  ImageViewTransform t{3.7, QPointF(-123.4, 56.7)};
  for (const QPointF p : {QPointF(0, 0), QPointF(12.25, 999.5), QPointF(-3, 7)}) {
    const QPointF back = t.ImageFromWidget(t.WidgetFromImage(p));
    CHECK_THAT(back.x(), WithinAbs(p.x(), 1e-12));
    CHECK_THAT(back.y(), WithinAbs(p.y(), 1e-12));
  }
  // Zooming about an anchor keeps the image point under it.
  const QPointF anchor(311.5, 207.25);
  const QPointF under = t.ImageFromWidget(anchor);
  const ImageViewTransform z = t.ZoomedAbout(anchor, 2.5);
  CHECK(z.scale == Approx(3.7 * 2.5));
  CHECK_THAT(z.ImageFromWidget(anchor).x(), WithinAbs(under.x(), 1e-9));
  CHECK_THAT(z.ImageFromWidget(anchor).y(), WithinAbs(under.y(), 1e-9));
  // A mouse event names a physical pixel's corner; its centre is half a physical pixel further.
  CHECK(PointerCentre(QPointF(10, 20), 1.0) == QPointF(10.5, 20.5));
  CHECK(PointerCentre(QPointF(10, 20), 2.0) == QPointF(10.25, 20.25));
}

TEST_CASE("ROI from two image points: pixels whose centres are inside, clipped to the image") {
  const QSize img(100, 80);
  CHECK(PixelRoiFromImagePoints(QPointF(10.25, 20.25), QPointF(30.25, 40.25), img) ==
        QRect(11, 21, 20, 20));
  CHECK(PixelRoiFromImagePoints(QPointF(30.25, 40.25), QPointF(10.25, 20.25), img) ==
        QRect(11, 21, 20, 20));
  CHECK(PixelRoiFromImagePoints(QPointF(-0.5, -0.5), QPointF(99.5, 79.5), img) ==
        QRect(0, 0, 100, 80));
  CHECK(PixelRoiFromImagePoints(QPointF(-50, -50), QPointF(500, 500), img) == QRect(0, 0, 100, 80));
  CHECK(PixelRoiFromImagePoints(QPointF(5.1, 5.1), QPointF(5.9, 5.9), img)
            .isEmpty());  // no centre inside
  CHECK(PixelRoiFromImagePoints(QPointF(200, 200), QPointF(300, 300), img).isEmpty());
}

TEST_CASE("a drawn pixel lands exactly where the mapping says, at any zoom") {
  test::App();
  CameraView view;
  Expose(view);
  CameraFrame f = BlackFrame(64, 48);
  f.image.at<uint8_t>(7, 10) = 255;  // image pixel (x 10, y 7)
  view.showFrame(f);
  view.setViewTransform({4.0, QPointF(20, 12)});
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "camera_pixel_mapping");
  const qreal dpr = shot.devicePixelRatio();
  auto grey = [&](double wx, double wy) { return qGray(shot.pixel(int(wx * dpr), int(wy * dpr))); };
  // Pixel (10, 7) covers widget [20 + 4 * 10, +4) x [12 + 4 * 7, +4) = [60, 64) x [40, 44).
  const QPointF c = view.viewTransform().WidgetFromImage(QPointF(10, 7));
  CHECK(c == QPointF(62, 42));
  CHECK(grey(60.2, 40.2) > 200);
  CHECK(grey(63.8, 43.8) > 200);
  CHECK(grey(59.8, 42) < 30);
  CHECK(grey(64.2, 42) < 30);
  CHECK(grey(62, 39.8) < 30);
  CHECK(grey(62, 44.2) < 30);
  // The mouse over that screen pixel names image pixel (10, 7).
  const QPointF ip = view.imageFromWidget(PointerCentre(QPointF(60, 43), 1.0));
  CHECK(qRound(ip.x()) == 10);
  CHECK(qRound(ip.y()) == 7);
}

TEST_CASE("wheel zoom keeps the image point under the cursor") {
  test::App();
  CameraView view;
  Expose(view);
  view.showFrame(BlackFrame(320, 240));
  REQUIRE(view.fitMode());
  const QPointF pos(123, 77);
  const QPointF before = view.imageFromWidget(PointerCentre(pos, view.devicePixelRatioF()));
  const double scale0 = view.viewTransform().scale;
  QWheelEvent wheel(pos, view.mapToGlobal(pos), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  CHECK(view.viewTransform().scale == Approx(scale0 * 1.25));
  CHECK_FALSE(view.fitMode());
  const QPointF after = view.imageFromWidget(PointerCentre(pos, view.devicePixelRatioF()));
  CHECK_THAT(after.x(), WithinAbs(before.x(), 1e-9));
  CHECK_THAT(after.y(), WithinAbs(before.y(), 1e-9));
  view.fitToWindow();
  CHECK(view.fitMode());
  CHECK(view.viewTransform().scale == Approx(2.0));
}

TEST_CASE("dragging selects an ROI in image pixels and emits it once") {
  test::App();
  CameraView view;
  view.resize(800, 600);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  view.showFrame(BlackFrame(400, 300));  // fit: scale 2, offset (0, 0)
  REQUIRE(view.viewTransform().scale == 2.0);
  QSignalSpy spy(&view, &CameraView::roiSelected);
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(21, 41));
  QTest::mouseMove(&view, QPoint(40, 60));
  QTest::mouseMove(&view, QPoint(61, 81));
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(61, 81));
  REQUIRE(spy.count() == 1);
  // Pointer centres (21.5, 41.5) and (61.5, 81.5) are image points (10.25, 20.25), (30.25, 40.25).
  CHECK(spy.at(0).at(0).toRect() == QRect(11, 21, 20, 20));
  CHECK(view.roi() == QRect(11, 21, 20, 20));
  // A click without dragging selects nothing; Esc clears the ROI.
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
  CHECK(spy.count() == 1);
  QSignalSpy cleared(&view, &CameraView::roiCleared);
  QTest::keyClick(&view, Qt::Key_Escape);
  CHECK(cleared.count() == 1);
  CHECK_FALSE(view.roi().isValid());
  // Middle drag pans and selects nothing.
  const QPointF offset0 = view.viewTransform().offset;
  QTest::mousePress(&view, Qt::MiddleButton, Qt::NoModifier, QPoint(200, 200));
  QTest::mouseMove(&view, QPoint(230, 210));
  QTest::mouseRelease(&view, Qt::MiddleButton, Qt::NoModifier, QPoint(230, 210));
  CHECK(view.viewTransform().offset - offset0 == QPointF(30, 10));
  CHECK(spy.count() == 1);
}

TEST_CASE("500 frames pushed at once are coalesced: few paints, the last frame shown") {
  test::App();
  CameraView view;
  Expose(view);
  test::Pump(60);
  const int paints0 = view.paintCount();
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= 500; ++i) view.sink()->PushFrame(BlackFrame(320, 240, i));
  });
  producer.join();
  test::Pump(300);
  const int paints = view.paintCount() - paints0;
  INFO("paints " << paints << ", frames shown " << view.displayedFrameCount());
  CHECK(view.displayedSequence() == 500);
  CHECK(view.displayedFrameCount() <= 3);  // all 500 arrived within one timer period or two
  CHECK(paints >= 1);
  CHECK(paints <= 12);  // 300 ms at 40 ms per tick, plus the resize paint
}

TEST_CASE("a still result is held: a live frame already on its way does not replace it") {
  test::App();
  CameraView view;
  Expose(view);
  view.sink()->PushFrame(BlackFrame(320, 240, 7));  // live, waiting for the next tick
  CameraFrame still = BlackFrame(320, 240, 0);
  HoleOverlay o;
  o.id = QStringLiteral("P1");
  still.holes.push_back(o);
  view.showStill(still);
  view.sink()->PushFrame(BlackFrame(320, 240, 8));  // pushed after the result
  test::Pump(200);
  CHECK(view.holdsStill());
  CHECK(view.displayedSequence() == 0);  // still the result, with its overlay
  view.resumeLive();
  view.sink()->PushFrame(BlackFrame(320, 240, 9));
  test::Pump(200);
  CHECK(view.displayedSequence() == 9);
}

TEST_CASE("the test pattern streams from its own thread at its rate without flooding the view") {
  test::App();
  TestPatternOptions opt;
  opt.width = 640;
  opt.height = 480;
  opt.px_per_mm = 8;
  opt.rate_hz = 100;
  opt.distinct_images = 2;
  TestPatternSource source(opt);
  CameraView view;
  view.resize(640, 480);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  REQUIRE(view.setSource(&source));
  QString error;
  CHECK_FALSE(source.Start(view.sink(), &error));  // already running
  CHECK_FALSE(error.isEmpty());
  test::Pump(1200);
  view.setSource(nullptr);  // stops the source
  const std::uint64_t last = view.displayedSequence();
  INFO("shown " << view.displayedFrameCount() << " of " << last);
  CHECK(last > 40);
  CHECK(view.displayedFrameCount() >= 5);
  CHECK(view.displayedFrameCount() < int(last));  // frames were dropped, not queued
  CHECK(view.imageSize() == QSize(640, 480));
  CHECK(view.focusMeasure() > 0);
  test::Pump(100);
  CHECK(view.displayedSequence() == last);  // nothing arrives after Stop()
  test::Dump(view.grab().toImage(), "camera_test_pattern");
}

TEST_CASE("bad frames and source failures show a message instead of crashing") {
  test::App();
  CameraView view;
  view.resize(400, 300);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  CameraFrame f;
  f.image = cv::Mat(10, 10, CV_32FC1, cv::Scalar(0.5));
  view.showFrame(f);
  CHECK(view.message().contains("cannot show"));
  CHECK(view.imageSize().isEmpty());
  view.showFrame(CameraFrame{});
  CHECK(view.message().contains("empty"));
  view.showFrame(BlackFrame(40, 30));
  CHECK(view.message().isEmpty());
  QSignalSpy spy(&view, &CameraView::sourceError);
  view.sink()->PushError(QStringLiteral("Camera timed out."));
  test::Pump(100);
  CHECK(spy.count() == 1);
  CHECK(view.message().contains("timed out"));
  TestPatternOptions bad;
  bad.width = 2;
  TestPatternSource source(bad);
  CHECK_FALSE(view.setSource(&source));
  CHECK(view.message().contains("invalid"));
}

TEST_CASE("a step's marks are drawn where they are expected: the spindle and the next target") {
  test::App();
  CameraView view;
  Expose(view);
  CameraFrame f = BlackFrame(160, 120);
  f.guides.push_back(GuideMark{GuideMark::Kind::kSpindle, QPointF(40, 30), 0, "spindle"});
  f.guides.push_back(GuideMark{GuideMark::Kind::kTarget, QPointF(120, 90), 5, "P2 expected"});
  view.showFrame(f);
  view.setViewTransform({2.0, QPointF(0, 0)});
  REQUIRE(view.displayedGuides().size() == 2);
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "camera_guides");
  const qreal dpr = shot.devicePixelRatio();
  auto at = [&](QPointF image_px, QPointF widget_offset) {
    const QPointF w = view.viewTransform().WidgetFromImage(image_px) + widget_offset;
    return QColor(shot.pixel(int(w.x() * dpr), int(w.y() * dpr)));
  };
  // The spindle's cross arm 15 px right of its centre: orange (red high, blue low).
  const QColor arm = at(QPointF(40, 30), QPointF(15, 0));
  CHECK(arm.red() > 200);
  CHECK(arm.blue() < 80);
  // The target's ring: radius max(10, 1.3 * 5 px * 2 + 6) = 19 px on screen, magenta; its centre
  // cross.
  const QColor ring = at(QPointF(120, 90), QPointF(0, -19));
  const QColor centre = at(QPointF(120, 90), QPointF(3, 0));
  CHECK(ring.red() > 200);
  CHECK(ring.blue() > 150);
  CHECK(centre.red() > 200);
  CHECK(centre.blue() > 150);
  // Away from both marks the image stays black.
  CHECK(qGray(at(QPointF(80, 60), QPointF(0, 0)).rgb()) < 30);

  // A spindle far outside the image: an orange arrow at the image's edge on its side (right).
  CameraFrame far = BlackFrame(160, 120, 2);
  far.guides.push_back(GuideMark{GuideMark::Kind::kSpindle, QPointF(5000, 60), 0, "spindle"});
  view.showFrame(far);
  const QImage shot2 = view.grab().toImage();
  test::Dump(shot2, "camera_guide_outside");
  const QRectF img = view.viewTransform().WidgetRectOfImage(QSize(160, 120));
  // The arrow's tip sits 24 px inside the image's right edge, on the image's middle row.
  const QPointF tip(img.right() - 24 - 8, view.viewTransform().WidgetFromImage(QPointF(0, 60)).y());
  const QColor a = QColor(shot2.pixel(int(tip.x() * dpr), int(tip.y() * dpr)));
  CHECK(a.red() > 200);
  CHECK(a.blue() < 80);
}

TEST_CASE("a mark's label near the image's right edge is drawn to its left, not cut") {
  // Seen on step 2 in German at 1280x800: "Spindelbohrung erwartet" ran past the image's edge.
  test::App();
  CameraView view;
  Expose(view);
  CameraFrame f = BlackFrame(320, 240);
  f.guides.push_back(
      GuideMark{GuideMark::Kind::kSpindle, QPointF(300, 120), 0, "Spindelbohrung erwartet"});
  view.showFrame(f);
  view.setViewTransform({2.0, QPointF(0, 0)});
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "camera_guide_label_edge");
  const QPointF mark = view.viewTransform().WidgetFromImage(QPointF(300, 120));
  // Orange label pixels well left of the mark (beyond its cross arms) and none right of it
  // beyond the arms: the whole label is inside the view.
  CHECK(OrangePixels(shot, 0, mark.x() - 40, mark.y() - 40, mark.y() + 40) > 50);
  CHECK(OrangePixels(shot, mark.x() + 40, 640, mark.y() - 40, mark.y() + 40) == 0);
}

TEST_CASE("the label of a mark outside the image sits beside its arrow, not over the image") {
  // Seen on step 2: "spindle axis (outside the image)" of an arrow at the lower left was drawn
  // towards the image's centre, over the spindle hole's rings.
  test::App();
  CameraView view;
  Expose(view);
  CameraFrame f = BlackFrame(320, 240);
  f.guides.push_back(GuideMark{GuideMark::Kind::kSpindle, QPointF(-400, 400), 0, "spindle"});
  view.showFrame(f);
  view.setViewTransform({2.0, QPointF(0, 0)});
  const QImage shot = view.grab().toImage();
  test::Dump(shot, "camera_guide_outside_label");
  // The arrow's tip: on the left edge (24 px in) at the row where the line from the centre to
  // the spindle crosses it.
  const QPointF o(320, 240), c = view.viewTransform().WidgetFromImage(QPointF(-400, 400));
  const QPointF d = c - o;
  const double k = (320 - 24) / std::abs(d.x());
  REQUIRE(k * std::abs(d.y()) < 240 - 24);  // it is the left edge the arrow sits on
  const QPointF tip = o + k * d;
  // The label right of the arrow on its row ...
  CHECK(OrangePixels(shot, tip.x() + 30, 400, tip.y() - 14, tip.y() + 14) > 50);
  // ... and nothing of it further up towards the centre.
  CHECK(OrangePixels(shot, 0, 640, 0, tip.y() - 20) == 0);
}

TEST_CASE("the camera's frame rate counts live frames only, not a still image's numbering") {
  // Seen on the wizard's step 4: "camera 456.4 fps" after step 3's still images (sequence 0)
  // when the live stream (sequence ~500) came back. The rate must be that of the live frames.
  test::App();
  CameraView view;
  view.resize(320, 240);
  view.setCoalesceIntervalMs(10);
  view.show();
  std::uint64_t seq = 5000;
  // Pushes live frames (at most 40 a second, the sequence one apart) for `ms`; the highest rate
  // the view showed meanwhile.
  auto stream = [&](int ms) {
    double highest = 0;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
      view.sink()->PushFrame(BlackFrame(64, 48, ++seq));
      QTest::qWait(25);
      highest = std::max(highest, view.sourceFps());
    }
    return highest;
  };
  const double before = stream(1300);
  CHECK(before > 0);
  CHECK(before < 60);
  view.showStill(BlackFrame(64, 48, 0));
  QTest::qWait(1100);  // a whole rate window over the still image
  view.resumeLive();
  seq = 90000;  // the stream's numbering goes on far from the still's
  const double after = stream(2300);
  // The rate is that of the frames pushed, never the jump 0 -> 90000 (or 5000 -> 0).
  CHECK(after > 0);
  CHECK(after < 60);
}

}  // namespace
}  // namespace drillcal::ui
