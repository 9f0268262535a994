#pragma once

#include "ui/review/review_tab.h"

#include <QString>
#include <QWidget>

class QLabel;
class QTabWidget;

namespace drillcal::ui {

class CompareView;
class HeadCheckView;
class LibraryPanel;
class SessionDetailView;
class TrendView;

// Session review for the engineer: the session library with filters, one session's steps with
// raw images, results and audit log, re-solve with other options, two sessions compared side by
// side, and the trend of compensation frames across sessions of one cell/workpiece. Shortcuts:
// Ctrl+1..4 the four tabs, F5 refresh the library, Ctrl+R re-solve, Ctrl+M compare the two
// selected sessions, Ctrl+T trend of the selected or open session.
class ReviewPage : public ReviewTab {
  Q_OBJECT
 public:
  // The four tabs, empty until a library folder or a session is given.
  explicit ReviewPage(QWidget* parent = nullptr);

  // Lists the sessions of `dir` in the library, off the GUI thread (call again to refresh); the
  // compare and trend choosers follow when the listing is in (LibraryPanel::listingChanged).
  void setLibraryDirectory(const QString& dir);
  // The plant database the library's source chooser offers (Settings > Plant library; empty:
  // none) and the folder under which its sessions are cached as read-only files.
  void setPlantDatabase(const QString& uri, const QString& cache_root);
  // The line above the tabs that says when the open or compared sessions come from the plant
  // database (and whether their images were published); hidden for a folder's files.
  QLabel* plantNoteLabel() const { return plant_note_; }
  // Shows that session's detail; false with `error` set when it cannot be read.
  bool openSession(const QString& path, QString* error);
  // Compares two sessions (shows the compare tab); false with `error` set when one cannot be read.
  bool compareSessions(const QString& a, const QString& b, QString* error);
  // Shows the trend of the cell/workpiece of the session at `path` (shows the trend tab).
  bool showTrendOf(const QString& path);

  // Tab indices.
  enum Tab { kLibraryTab, kDetailTab, kCompareTab, kTrendTab, kHeadCheckTab };
  // Shows one tab.
  void showTab(Tab tab);

  // Parts, for the app and tests.
  QTabWidget* tabs() const { return tabs_; }
  LibraryPanel* library() const { return library_; }
  SessionDetailView* detail() const { return detail_; }
  CompareView* compareView() const { return compare_; }
  TrendView* trendView() const { return trend_; }
  // The head checks of the library's folder (Ctrl+5), reloaded with every listing.
  HeadCheckView* headCheckView() const { return head_checks_; }

 signals:
  // A session was opened in the detail view.
  void sessionOpened(QString path);

 private:
  void refreshChoosers();
  void compareSelected();
  void showPlantNote(const QStringList& paths);

  QTabWidget* tabs_ = nullptr;
  LibraryPanel* library_ = nullptr;
  SessionDetailView* detail_ = nullptr;
  CompareView* compare_ = nullptr;
  TrendView* trend_ = nullptr;
  HeadCheckView* head_checks_ = nullptr;
  QLabel* plant_note_ = nullptr;
};

}  // namespace drillcal::ui
