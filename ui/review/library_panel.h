#pragma once

#include "core/session/session_library.h"
#include "ui/review/review_tab.h"

#include <QFutureWatcher>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QWidget>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;

namespace drillcal::ui {

class SessionTableModel;

// A session file of the database's cache: a read-only copy of a library session.
struct PlantCopy {
  QString note;         // what the view says about it ("From the plant database ...")
  QString source_host;  // the PC that published it
  QString source_path;  // the session file on that PC
};

// What one listing of the folder on the worker thread produced.
struct LibraryListing {
  QString dir;                                      // the folder listed (or the database's key)
  bool with_all = false;                            // `all` was listed too (unfiltered)
  std::vector<session::SessionListing> all, shown;  // unfiltered; matching the filter
  QString error;                                    // why the folder could not be listed
  QString folder;  // where the listed files are (the folder, or the database's cache folder)
  std::map<QString, PlantCopy> copies;  // the database's sessions: cache file -> its origin
  // The database only: how many sessions match the filter (`shown` holds the newest of them, at
  // most the page limit) and, with `with_all`, the library's size and names for the choosers.
  std::int64_t matched = -1, library_total = -1;
  std::vector<std::string> cells, workpieces, operators;
};

// Where the library lists from.
enum class LibrarySource { kFolder, kPlantDatabase };

// The session library: every session file of a folder in a table (core ListSessions), with
// filters for cell, workpiece, operator, verdict and date range (core SessionFilter) and a text
// search over all columns. Damaged or foreign files are listed with their reason. Beside the
// folder, the source chooser offers the plant database (docs/PLANT_LIBRARY.md): the same filters
// then select among every cell's sessions in the library (core plant::ListLibrary), and each
// listed session is read back into a read-only session file of a cache folder
// (plant::FetchSessionFile), so opening, compare and trend read it as they read a folder's files.
// The database is listed a page at a time: the newest 200 sessions that match the filters (the
// filters and the count applied by the server), "Load more" adds the next 200; compare, trend and
// the text search work on the sessions loaded. The review's connection is read-only.
class LibraryPanel : public ReviewTab {
  Q_OBJECT
 public:
  // Empty until setDirectory.
  explicit LibraryPanel(QWidget* parent = nullptr);

  // Lists the sessions of `dir` (again: refreshes) off the GUI thread; false with the reason
  // shown when it is not a folder. listingChanged() follows when the table is filled.
  bool setDirectory(const QString& dir);
  // True while a listing is pending or runs (filter changes are collected for 150 ms first).
  bool isListing() const;
  QString directory() const { return dir_; }
  // The plant database the source chooser offers (a libpq URI; empty: none set) and the folder
  // under which its sessions are cached; lists again when the database is the source.
  void setPlantDatabase(const QString& uri, const QString& cache_root);
  QString plantDatabase() const { return plant_uri_; }
  // Lists from the folder or the plant database (again: refreshes).
  void setSource(LibrarySource source);
  LibrarySource source() const;
  // The folder that holds the listed session files: the folder, or the database's cache folder.
  QString listedFolder() const { return listed_folder_; }
  // For a session file of the database's cache: what the view should say about it ("from the
  // plant database ...; its images were not published"); empty for a folder's file.
  QString plantNote(const QString& path) const;
  // For a session file of the database's cache: where it came from; nullptr for a folder's file.
  const PlantCopy* plantCopy(const QString& path) const;

  // Sessions of the database loaded per page (default 200; tests choose fewer). Lists again.
  void setPageSize(int sessions);
  int pageSize() const { return page_size_; }
  // The database: loads the next page of the sessions that match (off the GUI thread).
  void loadMore();
  // The database: how many sessions match the filters (-1 before the first listing, and for a
  // folder); the loaded ones are the newest of them.
  std::int64_t matchedSessions() const { return matched_; }

  // Paths of the rows shown now (after filters and search), top to bottom.
  QStringList visiblePaths() const;
  // Paths of the selected rows, top to bottom.
  QStringList selectedPaths() const;
  // Paths of the selected rows, oldest session first (the order a comparison uses).
  QStringList selectedPathsByDate() const;
  // Selects the rows of these paths (others are deselected).
  void selectPaths(const QStringList& paths);
  // Every readable session of the folder, unfiltered (for the compare and trend choosers).
  const std::vector<session::SessionListing>& allSessions() const { return all_; }
  // The filter built from the filter widgets (the text search is not part of it).
  session::SessionFilter currentFilter() const;
  // The status line ("4 of 6 session files").
  QString statusText() const;

  // Filter widgets, for keyboard focus and tests.
  QComboBox* sourceCombo() const { return source_; }
  QLineEdit* searchEdit() const { return search_; }
  QComboBox* cellCombo() const { return cell_; }
  QComboBox* workpieceCombo() const { return workpiece_; }
  QComboBox* operatorCombo() const { return operator_; }
  QComboBox* verdictCombo() const { return verdict_; }
  QCheckBox* fromCheck() const { return from_on_; }
  QDateEdit* fromEdit() const { return from_; }
  QCheckBox* toCheck() const { return to_on_; }
  QDateEdit* toEdit() const { return to_; }
  QTableView* table() const { return table_; }
  // "Load more": shown with the database while more sessions match than are loaded.
  QPushButton* loadMoreButton() const { return more_; }

 public slots:
  // Re-reads the folder with the current filters.
  void refresh();
  // Clears every filter and the search.
  void clearFilters();

 signals:
  // The engineer asked to open a session (double click, Enter or the Open button).
  void openRequested(const QString& path);
  // The engineer asked to compare the two selected sessions.
  void compareRequested(const QString& a, const QString& b);
  // The engineer asked for the trend of this session's cell and workpiece.
  void trendRequested(const QString& path);
  // The table (and allSessions(), after a refresh) shows a new listing.
  void listingChanged();

 private:
  void applyFilters();
  void requestListing(bool with_all);
  void startListing();
  void listed();
  void fillChoices();
  void setChoices(const std::vector<std::string>& cells, const std::vector<std::string>& workpieces,
                  const std::vector<std::string>& operators);
  void updateButtons();
  QString sourceKey() const;

  QString dir_;
  QString plant_uri_, cache_root_, listed_folder_;
  std::map<QString, PlantCopy> plant_copies_;  // cache file -> its note and origin
  QComboBox* source_ = nullptr;
  std::vector<session::SessionListing> all_;
  SessionTableModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QLineEdit* search_ = nullptr;
  QComboBox *cell_ = nullptr, *workpiece_ = nullptr, *operator_ = nullptr, *verdict_ = nullptr;
  QCheckBox *from_on_ = nullptr, *to_on_ = nullptr;
  QDateEdit *from_ = nullptr, *to_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton *open_ = nullptr, *compare_ = nullptr, *trend_ = nullptr, *clear_ = nullptr;
  QPushButton *folder_ = nullptr, *refresh_ = nullptr, *more_ = nullptr;
  int page_size_ = 200;
  int page_limit_ = 200;  // sessions of the database asked for (pages loaded x page size)
  std::int64_t matched_ = -1, library_total_ = -1;
  bool filling_ = false;
  QString error_;
  QFutureWatcher<LibraryListing> watcher_;
  QTimer debounce_;
  bool running_ = false;  // from startListing until listed()
  bool pending_ = false, pending_all_ = false;
};

}  // namespace drillcal::ui
