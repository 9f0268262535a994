// drillcal: the operator application (Qt6 Widgets). Options: --screenshots DIR writes a PNG of
// every screen and exits; --startup-time prints the time to the first paint of the start screen
// and until the wizard is ready; --session-dir DIR keeps the session files in DIR.
#include "app/gui/screenshots.h"
#include "drillcal/version.h"
#include "ui/app_settings.h"
#include "ui/main_window.h"
#include "ui/start_page.h"
#include "ui/ui_resources.h"
#include "ui/vtk_gl_widget.h"
#include "ui/wizard/wizard.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFont>
#include <QIcon>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

// Milliseconds since the kernel started this process (/proc/self/stat field 22, 10 ms ticks), or
// -1 when unavailable. Includes loading the shared libraries, which happens before main().
double MsSinceProcessStart() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::size_t pos = close + 2;
  for (int field = 3; field < 22 && pos != std::string::npos; ++field)
    pos = text.find(' ', pos) + 1;
  if (pos == std::string::npos || pos == 0) return -1;
  const double start_ticks = std::stod(text.substr(pos, text.find(' ', pos) - pos));
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double now_ms = now.tv_sec * 1000.0 + now.tv_nsec / 1e6;
  return now_ms - start_ticks * 1000.0 / double(sysconf(_SC_CLK_TCK));
}

// Prints the startup time once the start screen has been painted (and quits if asked).
class FirstPaintProbe : public QObject {
 public:
  FirstPaintProbe(Clock::time_point main_start, bool quit) : main_start_(main_start), quit_(quit) {}
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint && !done_) {
      done_ = true;
      // Report after this paint has been handled and the event loop is idle again.
      QTimer::singleShot(0, this, [this] {
        const double since_main =
            std::chrono::duration<double, std::milli>(Clock::now() - main_start_).count();
        std::printf(
            "drillcal: start screen painted %.0f ms after process start (%.0f ms after main)\n",
            MsSinceProcessStart(), since_main);
        std::fflush(stdout);
        if (quit_) QCoreApplication::quit();
      });
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  Clock::time_point main_start_;
  bool quit_;
  bool done_ = false;
};

// Runs `fn` once, after `widget` has been painted for the first time and the event loop is idle
// again (so nothing heavy delays the first screen).
class AfterFirstPaint : public QObject {
 public:
  explicit AfterFirstPaint(std::function<void()> fn) : fn_(std::move(fn)) {}
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint && fn_) {
      watched->removeEventFilter(this);
      QTimer::singleShot(0, this, [this] {
        auto fn = std::move(fn_);
        fn_ = nullptr;
        fn();
      });
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  std::function<void()> fn_;
};

// A readable base font for a shop-floor screen: at least 11 pt.
void UseReadableFont(QApplication& app) {
  QFont f = app.font();
  if (f.pointSizeF() < 11.0) f.setPointSizeF(11.0);
  app.setFont(f);
}

}  // namespace

int main(int argc, char** argv) {
  const Clock::time_point main_start = Clock::now();
  for (int i = 1; i < argc; ++i) {  // answered without a display
    if (std::string(argv[i]) == "--version" || std::string(argv[i]) == "-v") {
      std::printf("drillcal %s\n", drillcal::kVersion);
      return 0;
    }
  }
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    std::fprintf(
        stderr,
        "drillcal: no display found (DISPLAY and WAYLAND_DISPLAY are unset). Start it from the "
        "desktop, or for screenshots on a headless machine use: xvfb-run -a drillcal --screenshots "
        "DIR\n");
    return 1;
  }
  // OpenGL 3.2 core as the default format, but no Qt::AA_ShareOpenGLContexts: sharing makes the
  // QApplication constructor create a GL context, which cost 0.4-1 s here with Mesa llvmpipe (it
  // doubled the time to the first screen); the 3D view does not need it (see PreInitializeOpenGl).
  drillcal::ui::PreInitializeOpenGl(/*share_contexts=*/false);
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("drillcal"));
  QCoreApplication::setApplicationName(QStringLiteral("drillcal"));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(drillcal::kVersion));
  drillcal::ui::InitUiResources();
  QApplication::setWindowIcon(drillcal::ui::AppIcon());
  UseReadableFont(app);

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("drillcal: vision-based base detection for robot drilling cells"));
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption screenshots(QStringLiteral("screenshots"),
                                 QStringLiteral("Write a PNG of every screen into DIR and exit."),
                                 QStringLiteral("DIR"));
  QCommandLineOption size(QStringLiteral("size"),
                          QStringLiteral("Window size for --screenshots (default 1920x1080)."),
                          QStringLiteral("WxH"), QStringLiteral("1920x1080"));
  QCommandLineOption startup(
      QStringLiteral("startup-time"),
      QStringLiteral("Print the time until the start screen is first painted."));
  QCommandLineOption quit_after(
      QStringLiteral("quit-after-startup"),
      QStringLiteral("With --startup-time: exit right after the first paint."));
  QCommandLineOption session_dir(
      QStringLiteral("session-dir"),
      QStringLiteral("Keep session files in DIR (default: the settings' session folder)."),
      QStringLiteral("DIR"));
  parser.addOptions({screenshots, size, startup, quit_after, session_dir});
  parser.process(app);

  QSettings store;
  QStringList warnings;
  drillcal::ui::AppSettings settings = drillcal::ui::LoadSettings(store, &warnings);
  for (const QString& w : warnings) std::fprintf(stderr, "drillcal: %s\n", qPrintable(w));
  // Screenshots run a real session on the virtual cell; it goes to a temporary folder.
  QTemporaryDir screenshot_sessions;
  if (parser.isSet(screenshots)) settings.session_directory = screenshot_sessions.path();
  if (parser.isSet(session_dir)) settings.session_directory = parser.value(session_dir);

  drillcal::ui::MainWindow window(settings);
  std::unique_ptr<drillcal::ui::Wizard> wizard;  // destroyed before the window

  if (parser.isSet(screenshots)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    bool ok_w = false, ok_h = false;
    const int w = wh.size() == 2 ? wh[0].toInt(&ok_w) : 0;
    const int h = wh.size() == 2 ? wh[1].toInt(&ok_h) : 0;
    if (!ok_w || !ok_h || w < 640 || h < 480 || w > 8000 || h > 8000) {
      std::fprintf(
          stderr,
          "drillcal: --size must be WIDTHxHEIGHT between 640x480 and 8000x8000, got \"%s\"\n",
          qPrintable(parser.value(size)));
      return 2;
    }
    QString error;
    wizard = std::make_unique<drillcal::ui::Wizard>(window);
    const QStringList files = drillcal::gui::WriteScreenshots(
        window, wizard.get(), parser.value(screenshots), w, h, &error);
    for (const QString& f : files) std::printf("%s\n", qPrintable(QDir::toNativeSeparators(f)));
    if (!error.isEmpty()) {
      std::fprintf(stderr, "drillcal: %s\n", qPrintable(error));
      return 1;
    }
    return 0;
  }

  // With --quit-after-startup the app exits once the wizard is ready (after the first paint).
  FirstPaintProbe probe(main_start, /*quit=*/false);
  // The wizard (pages, charts, the workflow controller) is built once the start screen is up;
  // the virtual cell and the worker thread start only when a session is started or resumed.
  AfterFirstPaint build_wizard([&] {
    wizard = std::make_unique<drillcal::ui::Wizard>(window);
    wizard->offerResumableSession();
    if (parser.isSet(startup)) {
      std::printf("drillcal: wizard ready %.0f ms after process start\n", MsSinceProcessStart());
      std::fflush(stdout);
    }
    if (parser.isSet(quit_after)) QTimer::singleShot(0, &app, &QCoreApplication::quit);
  });
  if (window.startPage() != nullptr) {
    window.startPage()->installEventFilter(&build_wizard);
    if (parser.isSet(startup)) window.startPage()->installEventFilter(&probe);
  }
  window.show();
  const int rc = app.exec();
  wizard.reset();
  return rc;
}
