// drillcal: the operator application (Qt6 Widgets). Options: --screenshots DIR writes a PNG of
// every screen and exits; --startup-time prints the time to the first paint of the start screen
// and until the wizard is ready; --session-dir DIR keeps the session files in DIR; --stall-report
// runs a whole virtual-cell session and prints the GUI thread's stalls.
#include "app/gui/plant_wiring.h"
#include "app/gui/screenshots.h"
#include "app/gui/wizard_run.h"
#include "drillcal/version.h"
#include "ui/app_settings.h"
#include "ui/gui_stall_probe.h"
#include "ui/main_window.h"
#include "ui/start_page.h"
#include "ui/ui_resources.h"
#include "ui/vtk_gl_widget.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include "i18n/language.h"
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFont>
#include <QIcon>
#include <QMetaEnum>
#include <QSettings>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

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

// A QApplication that, when asked, times every event it delivers in the GUI thread and keeps the
// slow ones (longer than one 60 Hz frame): who received which event, how long it took. Only the
// outermost delivery of a nested one is kept (it contains the inner ones).
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  struct Slow {
    double ms;
    QString what;
  };
  bool timing = false;
  std::vector<Slow> slow;
  std::vector<Slow> paints;  // widget paints longer than 4 ms, at any depth
  bool notify(QObject* receiver, QEvent* event) override {
    if (!timing || QThread::currentThread() != thread())
      return QApplication::notify(receiver, event);
    const int type = event->type();  // the event may be deleted while delivered
    // And so may the receiver (a single-shot timer deletes itself): what names it is read before.
    const char* class_name = receiver ? receiver->metaObject()->className() : "?";
    const QString object_name = receiver ? receiver->objectName() : QString();
    ++depth_;
    if (depth_ == 1) (void)drillcal::ui::TakeGuiCallName();
    const Clock::time_point t0 = Clock::now();
    const bool r = QApplication::notify(receiver, event);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    --depth_;
    if (depth_ == 0) {
      const QByteArray call = drillcal::ui::TakeGuiCallName();  // a worker's signal, if one ran
      if (ms > 16.0)
        slow.push_back({ms, Describe(class_name, object_name, type) +
                                (call.isEmpty() ? QString() : " " + QString::fromLatin1(call))});
    }
    if (type == QEvent::Paint && ms > 4.0 && receiver)
      paints.push_back({ms, QString::fromLatin1(class_name) + " Paint"});
    return r;
  }

 private:
  static QString Describe(const char* class_name, const QString& object_name, int type) {
    QString name = QString::fromLatin1(class_name);
    if (!object_name.isEmpty()) name += "#" + object_name;
    const char* event_name = QMetaEnum::fromType<QEvent::Type>().valueToKey(type);
    return name + " " + (event_name ? QString::fromLatin1(event_name) : QString::number(type));
  }
  int depth_ = 0;
};

// --stall-report: the window shown, a whole virtual-cell session driven like an operator with the
// live view on, the GUI thread's stalls measured from the session's first click to its export.
int StallReportRun(TimedApplication& app, drillcal::ui::MainWindow& window,
                   std::unique_ptr<drillcal::ui::Wizard>& wizard) {
  window.resize(1600, 950);
  window.show();
  wizard = std::make_unique<drillcal::ui::Wizard>(window);
  drillcal::ui::GuiStallProbe probe;
  QString error;
  QTimer::singleShot(200, [&] {
    probe.start();
    app.timing = true;
    const bool ok = drillcal::gui::RunWizardOnVirtualCell(
        window, *wizard,
        [&](int step) {
          if (step < 5) probe.mark(QStringLiteral("step %1").arg(step + 1));
          return true;
        },
        &error, 120000, nullptr, /*live_view=*/true);
    probe.stop();
    app.timing = false;
    if (!ok && error.isEmpty()) error = QStringLiteral("the session did not complete");
    QCoreApplication::exit(ok ? 0 : 1);
  });
  const int rc = QApplication::exec();
  if (rc != 0) {
    std::fprintf(stderr, "drillcal: --stall-report: %s\n", qPrintable(error));
    return rc;
  }
  std::printf(
      "drillcal: GUI-thread stalls over a whole virtual-cell session with the live view: %s\n",
      qPrintable(probe.report().Text()));
  for (const auto& [name, r] : probe.phases())
    std::printf("  %-8s %s\n", qPrintable(name), qPrintable(r.Text()));
  // The slowest deliveries, by receiver and event (the wizard's own run loop excluded: it is the
  // outermost delivery of everything while it waits).
  std::map<QString, std::pair<int, double>> by_what;  // count, worst ms
  std::vector<TimedApplication::Slow> all = app.slow;
  all.insert(all.end(), app.paints.begin(), app.paints.end());
  for (const auto& s : all) {
    auto& [n, worst] = by_what[s.what];
    ++n;
    worst = std::max(worst, s.ms);
  }
  std::vector<std::pair<QString, std::pair<int, double>>> top(by_what.begin(), by_what.end());
  std::sort(top.begin(), top.end(),
            [](const auto& a, const auto& b) { return a.second.second > b.second.second; });
  for (std::size_t i = 0; i < top.size() && i < 12; ++i)
    std::printf("  slow event: %-60s %3d x, worst %6.1f ms\n", qPrintable(top[i].first),
                top[i].second.first, top[i].second.second);
  std::fflush(stdout);
  return 0;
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
  TimedApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("drillcal"));
  QCoreApplication::setApplicationName(QStringLiteral("drillcal"));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(drillcal::kVersion));
  drillcal::ui::InitUiResources();
  QApplication::setWindowIcon(drillcal::ui::AppIcon());
  drillcal::ui::UseReadableFont(app);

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
  QCommandLineOption stall_report(
      QStringLiteral("stall-report"),
      QStringLiteral(
          "Run a whole session on the virtual cell with the live view on, print how long "
          "the GUI thread stalled (p50, p99, max) and exit (temporary session folder)."));
  QCommandLineOption language(
      QStringLiteral("language"),
      QStringLiteral("Interface language for this run: en, de (default: the Settings' language); "
                     "pseudo marks every translated text (tests)."),
      QStringLiteral("CODE"));
  QCommandLineOption untranslated(
      QStringLiteral("untranslated-report"),
      QStringLiteral("With --screenshots and --language pseudo: write every visible text that is "
                     "not translated into FILE (empty when all are)."),
      QStringLiteral("FILE"));
  parser.addOptions(
      {screenshots, size, startup, quit_after, session_dir, stall_report, language, untranslated});
  parser.process(app);

  QSettings store;
  QStringList warnings;
  drillcal::ui::AppSettings settings = drillcal::ui::LoadSettings(store, &warnings);
  for (const QString& w : warnings) std::fprintf(stderr, "drillcal: %s\n", qPrintable(w));
  // Screenshots run a real session on the virtual cell; it goes to a temporary folder.
  QTemporaryDir screenshot_sessions;
  if (parser.isSet(screenshots) || parser.isSet(stall_report))
    settings.session_directory = screenshot_sessions.path();
  if (parser.isSet(session_dir)) settings.session_directory = parser.value(session_dir);
  // The language before the first window: every screen is built in it.
  const QString language_code = parser.isSet(language) ? parser.value(language) : settings.language;
  if (auto installed = drillcal::i18n::SetLanguage(language_code); !installed) {
    std::fprintf(stderr, "drillcal: %s\n", installed.error().message.c_str());
    if (parser.isSet(language)) return 2;
  }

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
    QStringList untranslated_texts;
    if (parser.isSet(untranslated))
      drillcal::gui::SetUntranslatedLog(
          &untranslated_texts,
          // The sample session's names (drillcal::gui::RunWizardOnVirtualCell) are data.
          {QStringLiteral("Wing panel WP-17"), QStringLiteral("J. Doe"),
           QStringLiteral("Sample run"), QStringLiteral("Virtual cell"),
           QStringLiteral("\u2014 virtual"),
           QStringLiteral("lsq"),                    // the method id as the files write it
           QStringLiteral("chip on the hole edge"),  // the re-measure's typed reason
           // The language names in their own language (Settings > Language).
           QStringLiteral("English"), QStringLiteral("Deutsch")});
    wizard = std::make_unique<drillcal::ui::Wizard>(window);
    const QStringList files = drillcal::gui::WriteScreenshots(
        window, wizard.get(), parser.value(screenshots), w, h, &error);
    for (const QString& f : files) std::printf("%s\n", qPrintable(QDir::toNativeSeparators(f)));
    if (parser.isSet(untranslated)) {
      QFile log(parser.value(untranslated));
      if (!log.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        std::fprintf(stderr, "drillcal: cannot write %s\n", qPrintable(log.fileName()));
        return 1;
      }
      for (const QString& line : untranslated_texts) log.write((line + QLatin1Char('\n')).toUtf8());
    }
    if (!error.isEmpty()) {
      std::fprintf(stderr, "drillcal: %s\n", qPrintable(error));
      return 1;
    }
    return 0;
  }

  if (parser.isSet(stall_report)) return StallReportRun(app, window, wizard);

  // With --quit-after-startup the app exits once the wizard is ready (after the first paint).
  FirstPaintProbe probe(main_start, /*quit=*/false);
  // The wizard (pages, charts, the workflow controller) is built once the start screen is up;
  // the virtual cell and the worker thread start only when a session is started or resumed.
  AfterFirstPaint build_wizard([&] {
    wizard = std::make_unique<drillcal::ui::Wizard>(window);
    // The plant library's background publishing (a child of the wizard, docs/PLANT_LIBRARY.md).
    new drillcal::gui::PlantPublishing(window, *wizard);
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
