#include "app/gui/screenshots.h"

#include "app/gui/demo_content.h"
#include "app/gui/wizard_run.h"
#include "ui/auth/login_dialog.h"
#include "ui/camera_view.h"
#include "ui/laser_fit_plot.h"
#include "ui/main_window.h"
#include "ui/review/review_page.h"
#include "ui/review/session_detail_view.h"
#include "ui/scene_view.h"
#include "ui/settings_dialog.h"
#include "ui/start_page.h"
#include "ui/visible_text.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/wizard.h"

#include "i18n/language.h"
#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace drillcal::gui {
namespace {

// Lets layouts, timers, charts and OpenGL settle before a grab.
void Settle(int ms) {
  QElapsedTimer t;
  t.start();
  do {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  } while (t.elapsed() < ms);
}

// With SetUntranslatedLog: every visible text of each screen that the pseudo language left
// (partly) unmarked, once per screen and text.
QStringList* g_untranslated = nullptr;
QStringList g_allowed_words;  // data phrases: names of the sample session

void LogUntranslated(const QWidget* w, const QString& screen) {
  if (g_untranslated == nullptr) return;
  for (const ui::VisibleText& t : ui::CollectVisibleTexts(w)) {
    QString text = t.text;
    for (const QString& data : g_allowed_words) text.replace(data, QStringLiteral(" "));
    const QStringList words = i18n::UncoveredWords(text);
    if (words.isEmpty()) continue;
    const QString line = QStringLiteral("%1: %2: \"%3\" -> %4")
                             .arg(screen, t.where, t.text.left(160), words.join(QLatin1Char(' ')));
    if (!g_untranslated->contains(line)) g_untranslated->append(line);
  }
}

bool Save(QWidget* w, const QDir& dir, const QString& name, QStringList* written, QString* error,
          int settle_ms = 150) {
  Settle(settle_ms);
  LogUntranslated(w, name);
  const QString path = dir.filePath(name + QStringLiteral(".png"));
  if (!w->grab().save(path, "PNG")) {
    if (error)
      *error = QStringLiteral("Could not write %1; check that the folder is writable.").arg(path);
    return false;
  }
  written->append(path);
  return true;
}

// A top-level frame around one widget, for the widget gallery.
struct Gallery {
  QWidget frame;
  explicit Gallery(QWidget* content, int w, int h) {
    auto* l = new QVBoxLayout(&frame);
    l->setContentsMargins(12, 12, 12, 12);
    content->setParent(&frame);
    l->addWidget(content);
    frame.resize(w, h);
    frame.show();
  }
};

// The review's tabs with the sessions of the session folder (the sample run's, and any others
// given with --session-dir): the newest session's detail (each of its tabs), the newest two
// compared (the newest with itself when it is alone), the trend of its cell and workpiece, and the
// folder's head checks; then the sign-in dialog as a refused attempt shows it.
bool SaveReviewTabs(ui::MainWindow& window, const QDir& dir, const QString& prefix,
                    QStringList* written, QString* error) {
  auto* review = window.stepPage(ui::WizardStep::kReview)->findChild<ui::ReviewPage*>();
  if (review == nullptr) return true;
  QStringList sessions;
  QFileInfoList found;
  QDirIterator it(window.settings().session_directory, {QStringLiteral("*.drillcal")}, QDir::Files,
                  QDirIterator::Subdirectories);
  while (it.hasNext()) found.append(QFileInfo(it.next()));
  std::sort(found.begin(), found.end(), [](const QFileInfo& a, const QFileInfo& b) {
    return a.lastModified() > b.lastModified();
  });
  // A head check is a session file too ("headcheck_...", core/workflow/head_check.h): it shows in
  // the head-check tab, not as a calibration session.
  for (const QFileInfo& f : found)
    if (!f.fileName().startsWith(QLatin1String("headcheck_")))
      sessions.append(f.absoluteFilePath());
  QString ignored;
  if (!sessions.isEmpty() && review->openSession(sessions[0], &ignored)) {
    if (auto* tabs = review->detail()->findChild<QTabWidget*>()) {
      // Not checked for untranslated text yet: the session's stored records (the audit log's
      // entries, the result list's method ids, the file's uuid) are shown as the file holds them
      // (docs/TRANSLATION.md).
      QStringList* log = g_untranslated;
      g_untranslated = nullptr;
      bool saved = true;
      for (int t = 0; t < tabs->count() && saved; ++t) {
        tabs->setCurrentIndex(t);
        const QString name = QStringLiteral("%1_session_%2").arg(prefix).arg(t + 1);
        saved = Save(&window, dir, name, written, error, 300);
      }
      g_untranslated = log;
      if (!saved) return false;
      tabs->setCurrentIndex(0);
    }
    review->compareSessions(sessions.size() > 1 ? sessions[1] : sessions[0], sessions[0], &ignored);
    if (!Save(&window, dir, prefix + QStringLiteral("_compare"), written, error, 300)) return false;
    review->showTrendOf(sessions[0]);
    if (!Save(&window, dir, prefix + QStringLiteral("_trend"), written, error, 300)) return false;
  }
  review->showTab(ui::ReviewPage::kHeadCheckTab);
  if (!Save(&window, dir, prefix + QStringLiteral("_head_checks"), written, error, 300))
    return false;
  review->showTab(ui::ReviewPage::kLibraryTab);

  // As the wizard asks to accept an amber result (Wizard, "Accept anyway"), after a refusal.
  ui::SignInRequest request;
  request.action = auth::Action::kAcceptResult;
  request.title = QCoreApplication::translate("Wizard", "Accept anyway (engineer)");
  request.text =
      QCoreApplication::translate(
          "Wizard",
          "The result of %1 is %2, not green. Accepting it is recorded in the session's "
          "audit log with your name, role and reason.")
          .arg(ui::WizardStepTitle(ui::WizardStep::kBase), ui::VerdictText(Verdict::kAmber));
  request.needs_reason = true;
  request.refusal =
      QCoreApplication::translate("QObject", "Say why: the reason is written to the audit log.");
  ui::LoginDialog login(request, &window);
  login.show();
  return Save(&login, dir, QStringLiteral("sign_in"), written, error);
}

}  // namespace

void SetUntranslatedLog(QStringList* log, const QStringList& allowed_words) {
  g_untranslated = log;
  g_allowed_words = allowed_words;
}

QStringList WriteScreenshots(ui::MainWindow& window, ui::Wizard* wizard, const QString& dir_path,
                             int width, int height, QString* error) {
  QStringList written;
  QDir dir(dir_path);
  if (!dir.mkpath(QStringLiteral("."))) {
    if (error) *error = QStringLiteral("Could not create the folder %1.").arg(dir_path);
    return written;
  }
  window.resize(width, height);
  window.show();
  auto name_of = [](ui::WizardStep step) {
    return QStringLiteral("%1_%2")
        .arg(static_cast<int>(step), 2, 10, QLatin1Char('0'))
        .arg(ui::WizardStepSlug(step));
  };
  window.goToStep(ui::WizardStep::kStart);
  if (!Save(&window, dir, name_of(ui::WizardStep::kStart), &written, error)) return written;
  if (wizard != nullptr) {
    // Each wizard page after its step ran for real on the virtual cell.
    bool saved = true;
    QString run_error;
    const bool ran = RunWizardOnVirtualCell(
        window, *wizard,
        [&](int step) {
          const auto s = static_cast<ui::WizardStep>(step);
          saved = Save(&window, dir, name_of(s), &written, error,
                       s == ui::WizardStep::kBase ? 600 : 200);
          return saved;
        },
        &run_error, 120000,
        [&](QWidget* d, const QString& name) {
          if (!Save(d, dir, name, &written, error, 200)) saved = false;
        });
    if (!saved) return written;
    if (!ran) {
      if (error)
        *error = QStringLiteral("The sample run on the virtual cell failed: %1").arg(run_error);
      return written;
    }
  } else {
    for (int i = 1; i < ui::kWizardStepCount - 1; ++i) {
      const auto step = static_cast<ui::WizardStep>(i);
      window.goToStep(step);
      if (!Save(&window, dir, name_of(step), &written, error)) return written;
    }
  }
  window.goToStep(ui::WizardStep::kReview);
  if (!Save(&window, dir, name_of(ui::WizardStep::kReview), &written, error)) return written;
  if (!SaveReviewTabs(window, dir, name_of(ui::WizardStep::kReview), &written, error))
    return written;
  // The start screen as it looks when an interrupted session exists.
  window.goToStep(ui::WizardStep::kStart);
  if (ui::StartPage* start = window.startPage()) {
    start->setMessage(QString());
    start->setRequest({window.settings().cell_name, QStringLiteral("Wing panel WP-17"),
                       QStringLiteral("J. Doe")});
    start->setResumableSession(ui::ResumableSession{
        QStringLiteral("2026-11-03T09-12-44"),
        // As the wizard describes a resumable session (Wizard::offerResumableSession).
        QCoreApplication::translate("Wizard", "%1 / %2, operator %3: %4")
            .arg(window.settings().cell_name, QStringLiteral("Wing panel WP-17"),
                 QStringLiteral("J. Doe"),
                 i18n::CoreText(std::string(
                     "resume at base_detection (2 measurements already taken in this step)"))),
        QDateTime(QDate(2026, 11, 3), QTime(9, 40))});
    if (!Save(&window, dir, QStringLiteral("00_start_with_resume"), &written, error))
      return written;
    start->setResumableSession(std::nullopt);
  }
  {
    ui::SettingsDialog dialog(window.settings(), &window);
    dialog.show();
    if (!Save(&dialog, dir, QStringLiteral("settings_devices"), &written, error)) return written;
    auto* tabs = dialog.findChild<QTabWidget*>();
    for (int t = 1; tabs != nullptr && t < tabs->count(); ++t) {
      tabs->setCurrentIndex(t);
      // The file name from the tab's title in letters, digits and '_' ("settings_plant_library").
      QString slug = tabs->tabText(t).remove(QLatin1Char('&')).toLower();
      slug.replace(QLatin1Char(' '), QLatin1Char('_'));
      slug.remove(QRegularExpression(QStringLiteral("[^a-z0-9_]")));
      const QString name = QStringLiteral("settings_%1").arg(slug);
      if (!Save(&dialog, dir, name, &written, error)) return written;
    }
  }
  window.hide();

  QString demo_error;
  {
    auto* view = new ui::SceneView;
    view->setContent(DemoScene(&demo_error));
    Gallery g(view, 1400, 900);
    Settle(300);  // the first OpenGL frame
    if (!Save(&g.frame, dir, QStringLiteral("widget_scene_view"), &written, error)) return written;
  }
  {
    auto* view = new ui::SceneView;
    // What an operator sees on a machine whose driver is too old (the text of VtkGlWidget's check).
    view->setOpenGlUnavailable(
        QCoreApplication::translate("VtkGlWidget",
                                    "The 3D view needs OpenGL %1, but the graphics driver offers "
                                    "only OpenGL %2. Install or update the graphics driver; "
                                    "everything else works.")
            .arg(QStringLiteral("3.2"), QStringLiteral("2.1")));
    Gallery g(view, 1000, 600);
    if (!Save(&g.frame, dir, QStringLiteral("widget_scene_no_opengl"), &written, error))
      return written;
  }
  {
    auto* view = new ui::CameraView;
    Gallery g(view, 1400, 1000);
    view->showFrame(DemoCameraFrame(&demo_error));
    view->setRoi(QRect(520, 330, 560, 540));
    if (!Save(&g.frame, dir, QStringLiteral("widget_camera_view"), &written, error)) return written;
    // Zoomed on P1 to show the sub-pixel overlay.
    view->setViewTransform(view->viewTransform().ZoomedAbout(
        view->viewTransform().WidgetFromImage(QPointF(799.5, 599.5)), 6.0));
    if (!Save(&g.frame, dir, QStringLiteral("widget_camera_view_zoom"), &written, error))
      return written;
  }
  {
    auto* plot = new ui::LaserFitPlot;
    const DemoLaser d = DemoLaserCalibration(&demo_error);
    plot->setData(d.heights_mm, d.readings_mm, d.fit);
    Gallery g(plot, 1200, 800);
    if (!Save(&g.frame, dir, QStringLiteral("widget_laser_fit"), &written, error)) return written;
  }
  {
    auto* plot = new ui::FrameTrendPlot;
    plot->setPoints(DemoTrend());
    plot->setTitle(
        QCoreApplication::translate("Screenshots", "Compensation frame of %1 / %2 across sessions")
            .arg(window.settings().cell_name, QStringLiteral("Wing panel WP-17")));
    Gallery g(plot, 1400, 900);
    if (!Save(&g.frame, dir, QStringLiteral("widget_frame_trend"), &written, error)) return written;
  }
  if (!demo_error.isEmpty() && error)
    *error = QStringLiteral("Sample content incomplete: %1").arg(demo_error);
  return written;
}

}  // namespace drillcal::gui
