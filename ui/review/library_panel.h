#pragma once

#include "core/session/session_library.h"

#include <QFutureWatcher>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QWidget>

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

// What one listing of the folder on the worker thread produced.
struct LibraryListing {
  QString dir;                                      // the folder listed
  bool with_all = false;                            // `all` was listed too (unfiltered)
  std::vector<session::SessionListing> all, shown;  // unfiltered; matching the filter
  QString error;                                    // why the folder could not be listed
};

// The session library: every session file of a folder in a table (core ListSessions), with
// filters for cell, workpiece, operator, verdict and date range (core SessionFilter) and a text
// search over all columns. Damaged or foreign files are listed with their reason.
class LibraryPanel : public QWidget {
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
  void updateButtons();

  QString dir_;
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
  QPushButton *folder_ = nullptr, *refresh_ = nullptr;
  bool filling_ = false;
  QString error_;
  QFutureWatcher<LibraryListing> watcher_;
  QTimer debounce_;
  bool running_ = false;  // from startListing until listed()
  bool pending_ = false, pending_all_ = false;
};

}  // namespace drillcal::ui
