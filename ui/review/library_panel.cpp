#include "ui/review/library_panel.h"

#include "core/plant/library_session_file.h"
#include "core/plant/plant_library.h"
#include "core/session/schema.h"
#include "core/session/session_store.h"
#include "core/workflow/head_check.h"
#include "ui/review/session_table_model.h"

#include "i18n/language.h"
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <set>

namespace drillcal::ui {

namespace {

QComboBox* MakeChoice(QWidget* parent, const QString& all) {
  auto* c = new QComboBox(parent);
  c->setEditable(true);  // the filter is a substring match: the engineer may type part of a name
  c->setInsertPolicy(QComboBox::NoInsert);
  c->lineEdit()->setPlaceholderText(all);
  c->setMinimumContentsLength(14);
  // As wide as 14 characters, never as the longest name in it: a long cell or workpiece name
  // made the filter rows (and the whole review) wider than a 1280 px screen.
  c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  return c;
}

// "db.plant:5432/drillcal" for the status line (never the user or a password).
QString DatabaseLabel(const QString& uri) {
  auto a = plant::ParseServerAddress(uri.trimmed().toStdString());
  if (!a) return QObject::tr("(bad URI)");
  return QString::fromStdString(a->Label() + "/" + a->dbname);
}

// The newest `limit` of the plant database's sessions matching `filter`, each read back into a
// session file of the cache folder, and how many match; with `with_all` also the library's names
// for the choosers, and the cache loses the files of sessions the library no longer holds
// (worker thread).
LibraryListing ListPlantDatabase(const QString& key, const std::string& uri,
                                 const std::string& cache_root,
                                 const session::SessionFilter& filter, bool with_all, int limit) {
  LibraryListing out;
  out.dir = key;
  out.with_all = with_all;
  auto folder = plant::LibraryCacheFolder(cache_root, uri);
  if (!folder) {
    out.error = QObject::tr("plant database: %1").arg(i18n::CoreText(folder.error().message));
    return out;
  }
  out.folder = QString::fromStdString(*folder);
  auto db = plant::ConnectReadOnly(uri);
  if (!db) {
    const QString why = i18n::CoreText(db.error().message);
    out.error = plant::IsUnreachable(db.error())
                    ? QObject::tr("plant database unreachable: %1").arg(why)
                    : QObject::tr("plant database: %1").arg(why);
    return out;
  }
  std::map<std::string, session::SessionListing> fetched;  // by uuid: all and shown share files
  auto to_listings = [&](const std::vector<plant::LibrarySession>& sessions) {
    std::vector<session::SessionListing> rows;
    for (const plant::LibrarySession& l : sessions) {
      if (auto it = fetched.find(l.uuid); it != fetched.end()) {
        rows.push_back(it->second);
        continue;
      }
      session::SessionListing x;
      auto f = plant::FetchSessionFile(**db, l.uuid, *folder);
      x.path = f ? f->path : *folder + "/" + l.uuid + session::kSessionExtension;
      x.readable = f.ok();
      if (!f) x.error = f.error().message;
      x.uuid = l.uuid;
      x.created_utc = l.started_utc;
      x.cell = l.cell;
      x.workpiece = l.workpiece;
      x.operator_name = l.operator_name;
      x.software_version = l.software_version;
      x.schema_version = session::kSchemaVersion;
      x.measurements = l.measurements;
      x.results = l.results;
      x.verdict = l.verdict;
      x.resume.complete = l.complete;
      x.resume.message = l.status;
      if (f) {
        QString note =
            QObject::tr(
                "From the plant database (read-only copy), published by %1 from "
                "%2, revision %3.")
                .arg(QString::fromStdString(l.source_host), QString::fromStdString(l.source_path))
                .arg(l.revision);
        if (f->images_missing > 0)
          note += QObject::tr(" Its %1 images were not published: the image views are empty.")
                      .arg(f->images_missing);
        out.copies[QString::fromStdString(f->path)] = PlantCopy{
            note, QString::fromStdString(l.source_host), QString::fromStdString(l.source_path)};
      }
      fetched[l.uuid] = x;
      rows.push_back(std::move(x));
    }
    workflow::AnnotateHeadChecks(*folder, &rows);
    return rows;
  };
  auto fail = [&](const Error& e) {
    out.error = plant::IsUnreachable(e)
                    ? QObject::tr("plant database unreachable: %1").arg(i18n::CoreText(e.message))
                    : QObject::tr("plant database: %1").arg(i18n::CoreText(e.message));
    return out;
  };
  if (with_all) {
    auto names = plant::ListLibraryNames(**db);
    if (!names) return fail(names.error());
    out.cells = std::move(names->cells);
    out.workpieces = std::move(names->workpieces);
    out.operators = std::move(names->operators);
    out.library_total = names->sessions;
    auto all = plant::ListLibrary(**db);  // the rows only (no file is fetched): for the prune
    if (!all) return fail(all.error());
    std::vector<std::string> keep;
    for (const auto& l : *all) keep.push_back(l.uuid);
    plant::PruneSessionCache(*folder, keep);
  }
  auto matched = plant::CountLibrary(**db, filter);
  if (!matched) return fail(matched.error());
  out.matched = *matched;
  auto shown = plant::ListLibrary(**db, filter, plant::LibraryPaging{limit, 0});
  if (!shown) return fail(shown.error());
  out.shown = to_listings(*shown);
  out.all = out.shown;  // compare and trend choose among the sessions loaded
  return out;
}

}  // namespace

LibraryPanel::LibraryPanel(QWidget* parent) : ReviewTab(parent) {
  model_ = new SessionTableModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setFilterKeyColumn(-1);

  search_ = new QLineEdit(this);
  search_->setPlaceholderText(tr("search all columns"));
  search_->setClearButtonEnabled(true);
  cell_ = MakeChoice(this, tr("any cell"));
  workpiece_ = MakeChoice(this, tr("any workpiece"));
  operator_ = MakeChoice(this, tr("any operator"));
  verdict_ = new QComboBox(this);
  verdict_->addItem(tr("any verdict"), QString());
  verdict_->addItem(tr("green"), QStringLiteral("green"));
  verdict_->addItem(tr("amber"), QStringLiteral("amber"));
  verdict_->addItem(tr("red"), QStringLiteral("red"));
  from_on_ = new QCheckBox(tr("&From"), this);
  from_ = new QDateEdit(QDate::currentDate().addMonths(-1), this);
  from_->setCalendarPopup(true);
  from_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  to_on_ = new QCheckBox(tr("&To"), this);
  to_ = new QDateEdit(QDate::currentDate(), this);
  to_->setCalendarPopup(true);
  to_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  clear_ = new QPushButton(tr("Cl&ear filters"), this);

  source_ = new QComboBox(this);
  source_->setObjectName(QStringLiteral("LibrarySource"));
  source_->addItem(tr("Folder"), static_cast<int>(LibrarySource::kFolder));
  source_->addItem(tr("Plant database"), static_cast<int>(LibrarySource::kPlantDatabase));
  source_->setToolTip(
      tr("Folder: the session files of one folder. Plant database: every cell's sessions in the "
         "plant library (Settings > Plant library), read-only."));

  auto* filters = new QGridLayout;
  auto label = [&](const QString& text, QWidget* buddy) {
    auto* l = new QLabel(text, this);
    l->setBuddy(buddy);
    return l;
  };
  // Three rows, so the panel fits beside the step list in a 1280 px window (two rows made the
  // review scroll sideways there): search; cell, workpiece, operator; verdict, dates, clear.
  filters->addWidget(label(tr("&Search:"), search_), 0, 0);
  filters->addWidget(search_, 0, 1, 1, 3);
  // The source beside the search (on the button row it pushed the buttons out of a 1280 px
  // window): the folder of the Folder... button, or the plant database.
  filters->addWidget(label(tr("So&urce:"), source_), 0, 4);
  filters->addWidget(source_, 0, 5);
  filters->addWidget(label(tr("Ce&ll:"), cell_), 1, 0);
  filters->addWidget(cell_, 1, 1);
  filters->addWidget(label(tr("&Workpiece:"), workpiece_), 1, 2);
  filters->addWidget(workpiece_, 1, 3);
  filters->addWidget(label(tr("O&perator:"), operator_), 1, 4);
  filters->addWidget(operator_, 1, 5);
  filters->addWidget(label(tr("&Verdict:"), verdict_), 2, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(verdict_);
  row->addSpacing(12);
  row->addWidget(from_on_);
  row->addWidget(from_);
  row->addSpacing(12);
  row->addWidget(to_on_);
  row->addWidget(to_);
  row->addStretch(1);
  row->addWidget(clear_);
  filters->addLayout(row, 2, 1, 1, 5);
  filters->setColumnStretch(1, 1);
  filters->setColumnStretch(3, 1);
  filters->setColumnStretch(5, 1);

  table_ = new QTableView(this);
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);

  status_ = new QLabel(this);
  more_ = new QPushButton(tr("Load &more"), this);
  more_->setObjectName(QStringLiteral("LibraryLoadMore"));
  more_->setToolTip(
      tr("Loads the next older sessions of the plant database that match the "
         "filters."));
  more_->hide();
  folder_ = new QPushButton(tr("Fol&der..."), this);
  folder_->setToolTip(tr("Choose the folder that holds the session files (*.drillcal)."));
  refresh_ = new QPushButton(tr("Refresh (F5)"), this);
  open_ = new QPushButton(tr("&Open session"), this);
  compare_ = new QPushButton(tr("Co&mpare selected (Ctrl+M)"), this);
  trend_ = new QPushButton(tr("T&rend of this cell/workpiece"), this);
  // The status (it names the folder, which can be long) wraps on its own line: on one line with
  // the buttons it pushed the Trend button off a 1600 px window.
  status_->setObjectName(QStringLiteral("LibraryStatus"));
  status_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(folder_);
  buttons->addWidget(refresh_);
  buttons->addStretch(1);
  buttons->addWidget(open_);
  buttons->addWidget(compare_);
  buttons->addWidget(trend_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(filters);
  layout->addWidget(table_, 1);
  // "Load more" beside the status line that counts what is loaded (the button row is full at
  // 1280 px).
  auto* status_row = new QHBoxLayout;
  status_row->addWidget(status_, 1);
  status_row->addWidget(more_);
  layout->addLayout(status_row);
  layout->addLayout(buttons);

  setTabOrder(search_, cell_);
  setTabOrder(cell_, workpiece_);
  setTabOrder(workpiece_, operator_);
  setTabOrder(operator_, verdict_);
  setTabOrder(verdict_, from_on_);
  setTabOrder(from_on_, from_);
  setTabOrder(from_, to_on_);
  setTabOrder(to_on_, to_);
  setTabOrder(to_, clear_);
  // The source after the filters (it changes what the filters select from), then the table.
  setTabOrder(clear_, source_);
  setTabOrder(source_, table_);
  setTabOrder(table_, folder_);
  setTabOrder(folder_, refresh_);
  setTabOrder(refresh_, open_);
  setTabOrder(open_, compare_);
  setTabOrder(compare_, trend_);

  connect(search_, &QLineEdit::textChanged, this, [this](const QString& text) {
    proxy_->setFilterFixedString(text);
    updateButtons();
  });
  for (QComboBox* c : {cell_, workpiece_, operator_}) {
    connect(c, &QComboBox::currentTextChanged, this, [this] {
      if (!filling_) applyFilters();
    });
  }
  connect(verdict_, &QComboBox::currentIndexChanged, this, [this] {
    if (!filling_) applyFilters();
  });
  for (QCheckBox* c : {from_on_, to_on_}) {
    connect(c, &QCheckBox::toggled, this, [this] {
      if (!filling_) applyFilters();
    });
  }
  for (QDateEdit* d : {from_, to_}) {
    connect(d, &QDateEdit::dateChanged, this, [this] {
      if (from_on_->isChecked() || to_on_->isChecked()) applyFilters();
    });
  }
  connect(source_, &QComboBox::currentIndexChanged, this, [this] { setSource(source()); });
  connect(clear_, &QPushButton::clicked, this, &LibraryPanel::clearFilters);
  connect(refresh_, &QPushButton::clicked, this, &LibraryPanel::refresh);
  connect(more_, &QPushButton::clicked, this, &LibraryPanel::loadMore);
  connect(folder_, &QPushButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Folder of session files"), dir_);
    if (!dir.isEmpty()) setDirectory(dir);
  });
  debounce_.setSingleShot(true);
  debounce_.setInterval(150);
  connect(&debounce_, &QTimer::timeout, this, [this] { requestListing(false); });
  connect(&watcher_, &QFutureWatcher<LibraryListing>::finished, this, &LibraryPanel::listed);
  connect(table_, &QTableView::activated, this, [this](const QModelIndex& index) {
    emit openRequested(index.data(SessionTableModel::kPathRole).toString());
  });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &LibraryPanel::updateButtons);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QStringList sel = selectedPaths();
    if (!sel.isEmpty()) emit openRequested(sel.front());
  });
  connect(compare_, &QPushButton::clicked, this, [this] {
    const QStringList sel = selectedPathsByDate();
    if (sel.size() == 2) emit compareRequested(sel[0], sel[1]);
  });
  connect(trend_, &QPushButton::clicked, this, [this] {
    const QStringList sel = selectedPaths();
    if (!sel.isEmpty()) emit trendRequested(sel.front());
  });
  updateButtons();
}

LibrarySource LibraryPanel::source() const {
  return static_cast<LibrarySource>(source_->currentData().toInt());
}

QString LibraryPanel::sourceKey() const {
  return source() == LibrarySource::kPlantDatabase ? QStringLiteral("plant:") + plant_uri_ : dir_;
}

void LibraryPanel::setSource(LibrarySource source) {
  const int i = source_->findData(static_cast<int>(source));
  if (source_->currentIndex() != i) {
    source_->setCurrentIndex(i);  // comes back here through currentIndexChanged
    return;
  }
  folder_->setEnabled(source == LibrarySource::kFolder);
  page_limit_ = page_size_;
  matched_ = library_total_ = -1;
  all_.clear();
  model_->setListing({});
  listed_folder_.clear();
  if (source == LibrarySource::kFolder) {
    error_.clear();
    if (dir_.isEmpty()) {
      updateButtons();
      emit listingChanged();
    } else {
      setDirectory(dir_);
    }
    return;
  }
  requestListing(true);
}

void LibraryPanel::setPlantDatabase(const QString& uri, const QString& cache_root) {
  const bool changed = uri.trimmed() != plant_uri_ || cache_root != cache_root_;
  plant_uri_ = uri.trimmed();
  cache_root_ = cache_root;
  if (changed && source() == LibrarySource::kPlantDatabase) setSource(source());
}

QString LibraryPanel::plantNote(const QString& path) const {
  const PlantCopy* c = plantCopy(path);
  return c ? c->note : QString();
}

const PlantCopy* LibraryPanel::plantCopy(const QString& path) const {
  const auto it = plant_copies_.find(path);
  return it == plant_copies_.end() ? nullptr : &it->second;
}

bool LibraryPanel::setDirectory(const QString& dir) {
  dir_ = dir;
  if (source() == LibrarySource::kPlantDatabase) {
    requestListing(true);  // a visit refreshes what is shown: the database
    return true;
  }
  if (!QFileInfo(dir).isDir()) {
    all_.clear();
    model_->setListing({});
    error_ = tr("'%1' is not a folder: choose the folder that holds the session files.").arg(dir);
    updateButtons();
    emit listingChanged();
    return false;
  }
  requestListing(true);
  return true;
}

void LibraryPanel::setPageSize(int sessions) {
  page_size_ = std::max(1, sessions);
  page_limit_ = page_size_;
  if (source() == LibrarySource::kPlantDatabase) requestListing(false);
}

void LibraryPanel::loadMore() {
  if (source() != LibrarySource::kPlantDatabase) return;
  page_limit_ += page_size_;
  requestListing(false);
}

bool LibraryPanel::isListing() const { return debounce_.isActive() || running_ || pending_; }

void LibraryPanel::requestListing(bool with_all) {
  debounce_.stop();
  if (source() == LibrarySource::kPlantDatabase && plant_uri_.isEmpty() && !running_) {
    all_.clear();
    model_->setListing({});
    error_ = tr("No plant database set: enter its URI in Settings > Plant library.");
    updateButtons();
    emit listingChanged();
    return;
  }
  pending_all_ = pending_all_ || with_all;
  if (running_) {
    pending_ = true;  // started again when the running one ends
    return;
  }
  startListing();
}

void LibraryPanel::startListing() {
  pending_ = false;
  const bool with_all = pending_all_;
  pending_all_ = false;
  const QString dir = dir_;
  const session::SessionFilter filter = currentFilter();
  running_ = true;
  more_->setEnabled(false);
  if (source() == LibrarySource::kPlantDatabase) {
    status_->setText(tr("Reading the plant database %1 ...").arg(DatabaseLabel(plant_uri_)));
    const QString key = sourceKey();
    const std::string uri = plant_uri_.toStdString(), root = cache_root_.toStdString();
    const int limit = page_limit_;
    watcher_.setFuture(QtConcurrent::run([key, uri, root, filter, with_all, limit]() {
      return ListPlantDatabase(key, uri, root, filter, with_all, limit);
    }));
    return;
  }
  status_->setText(tr("Reading %1 ...").arg(dir));
  watcher_.setFuture(QtConcurrent::run([dir, filter, with_all]() {
    LibraryListing out;
    out.dir = dir;
    out.folder = dir;
    out.with_all = with_all;
    if (with_all) {
      auto all = session::ListSessions(dir.toStdString());
      if (!all) {
        out.error = i18n::CoreText(all.error().message);
        return out;
      }
      out.all = std::move(*all);
      workflow::AnnotateHeadChecks(dir.toStdString(), &out.all);
    }
    auto shown = session::ListSessions(dir.toStdString(), filter);
    if (!shown) {
      out.error = i18n::CoreText(shown.error().message);
    } else {
      out.shown = std::move(*shown);
      // Head checks show their own verdict (within / not judged / drift) and summary.
      workflow::AnnotateHeadChecks(dir.toStdString(), &out.shown);
    }
    return out;
  }));
}

void LibraryPanel::listed() {
  running_ = false;  // (the future ends before this queued call: isRunning() is not enough)
  LibraryListing r = watcher_.result();
  if (r.dir == sourceKey()) {
    const QStringList keep = selectedPaths();
    error_ = r.error;
    listed_folder_ = r.error.isEmpty() ? r.folder : QString();
    const bool database = source() == LibrarySource::kPlantDatabase;
    if (r.with_all) {
      all_ = std::move(r.all);
      if (database) {
        setChoices(r.cells, r.workpieces, r.operators);
        library_total_ = r.library_total;
      } else {
        fillChoices();
      }
      plant_copies_.clear();
    } else if (database) {
      all_ = std::move(r.all);  // the sessions loaded now
    }
    matched_ = database ? r.matched : -1;
    if (!r.error.isEmpty()) all_.clear();
    for (auto& [path, copy] : r.copies) plant_copies_[path] = copy;
    model_->setListing(std::move(r.shown));
    table_->resizeColumnsToContents();
    for (int c = 0; c < SessionTableModel::kRemark; ++c)
      table_->setColumnWidth(c, table_->columnWidth(c) + 16);
    selectPaths(keep);
    updateButtons();
  } else {
    pending_ = true;
    pending_all_ = true;  // the folder changed meanwhile
  }
  if (pending_) {
    startListing();
    return;
  }
  emit listingChanged();
}

void LibraryPanel::refresh() {
  if (source() == LibrarySource::kPlantDatabase)
    requestListing(true);
  else if (!dir_.isEmpty())
    setDirectory(dir_);
}

void LibraryPanel::fillChoices() {
  auto names = [&](auto field) {
    std::set<std::string> set;
    for (const auto& l : all_)
      if (l.readable && !(l.*field).empty()) set.insert(l.*field);
    return std::vector<std::string>(set.begin(), set.end());
  };
  setChoices(names(&session::SessionListing::cell), names(&session::SessionListing::workpiece),
             names(&session::SessionListing::operator_name));
}

void LibraryPanel::setChoices(const std::vector<std::string>& cells,
                              const std::vector<std::string>& workpieces,
                              const std::vector<std::string>& operators) {
  filling_ = true;
  auto fill = [&](QComboBox* c, const std::vector<std::string>& names) {
    const QString keep = c->currentText();
    c->clear();
    c->addItem(QString());
    for (const auto& n : names) c->addItem(QString::fromStdString(n));
    c->setCurrentText(keep);
  };
  fill(cell_, cells);
  fill(workpiece_, workpieces);
  fill(operator_, operators);
  filling_ = false;
}

session::SessionFilter LibraryPanel::currentFilter() const {
  session::SessionFilter f;
  f.cell = cell_->currentText().trimmed().toStdString();
  f.workpiece = workpiece_->currentText().trimmed().toStdString();
  f.operator_name = operator_->currentText().trimmed().toStdString();
  const QString v = verdict_->currentData().toString();
  if (!v.isEmpty()) {
    auto parsed = session::ParseVerdict(v.toStdString());
    if (parsed) f.verdict = *parsed;
  }
  if (from_on_->isChecked()) f.from_date = from_->date().toString(Qt::ISODate).toStdString();
  if (to_on_->isChecked()) f.to_date = to_->date().toString(Qt::ISODate).toStdString();
  return f;
}

void LibraryPanel::applyFilters() {
  page_limit_ = page_size_;  // a new selection starts with its newest page
  if (!dir_.isEmpty() || source() == LibrarySource::kPlantDatabase) debounce_.start();
}

void LibraryPanel::clearFilters() {
  filling_ = true;  // one listing for all the changes below
  search_->clear();
  cell_->setCurrentText(QString());
  workpiece_->setCurrentText(QString());
  operator_->setCurrentText(QString());
  from_on_->setChecked(false);
  to_on_->setChecked(false);
  verdict_->setCurrentIndex(0);
  filling_ = false;
  page_limit_ = page_size_;
  if (!dir_.isEmpty() || source() == LibrarySource::kPlantDatabase) requestListing(false);
}

QStringList LibraryPanel::visiblePaths() const {
  QStringList out;
  for (int r = 0; r < proxy_->rowCount(); ++r)
    out << proxy_->index(r, 0).data(SessionTableModel::kPathRole).toString();
  return out;
}

QStringList LibraryPanel::selectedPaths() const {
  QStringList out;
  if (!table_->selectionModel()) return out;
  QModelIndexList rows = table_->selectionModel()->selectedRows();
  std::sort(rows.begin(), rows.end(),
            [](const QModelIndex& a, const QModelIndex& b) { return a.row() < b.row(); });
  for (const auto& i : rows) out << i.data(SessionTableModel::kPathRole).toString();
  return out;
}

QStringList LibraryPanel::selectedPathsByDate() const {
  QStringList sel = selectedPaths();
  auto created = [this](const QString& path) {
    for (const auto& l : all_)
      if (QString::fromStdString(l.path) == path) return l.created_utc;
    return std::string();
  };
  std::stable_sort(sel.begin(), sel.end(), [&](const QString& a, const QString& b) {
    return created(a) < created(b);  // ISO 8601 UTC text sorts by time
  });
  return sel;
}

void LibraryPanel::selectPaths(const QStringList& paths) {
  auto* sel = table_->selectionModel();
  sel->clearSelection();
  for (int r = 0; r < proxy_->rowCount(); ++r) {
    const QModelIndex i = proxy_->index(r, 0);
    if (paths.contains(i.data(SessionTableModel::kPathRole).toString())) {
      sel->select(i, QItemSelectionModel::Select | QItemSelectionModel::Rows);
      sel->setCurrentIndex(i, QItemSelectionModel::NoUpdate);
    }
  }
}

QString LibraryPanel::statusText() const { return status_->text(); }

void LibraryPanel::updateButtons() {
  const QStringList sel = selectedPaths();
  open_->setEnabled(sel.size() >= 1);
  compare_->setEnabled(sel.size() == 2);
  trend_->setEnabled(sel.size() >= 1);
  const qint64 loaded = static_cast<qint64>(model_->listings().size());
  const bool more =
      source() == LibrarySource::kPlantDatabase && error_.isEmpty() && matched_ > loaded;
  more_->setVisible(more);
  more_->setEnabled(more && !running_);
  if (!error_.isEmpty()) {
    status_->setText(error_);
  } else if (source() == LibrarySource::kPlantDatabase) {
    int damaged = 0;
    for (const auto& l : model_->listings()) damaged += !l.readable;
    const QLocale locale;
    QString text = tr("%1 of %2 sessions in the plant database %3 (read-only)")
                       .arg(locale.toString(proxy_->rowCount()))
                       .arg(locale.toString(library_total_ >= 0 ? library_total_ : loaded))
                       .arg(DatabaseLabel(plant_uri_));
    if (damaged > 0) text += tr(" (%1 cannot be read)").arg(damaged);
    if (more)
      text += tr("; the newest %1 of the %2 that match are loaded")
                  .arg(locale.toString(loaded), locale.toString(matched_));
    status_->setText(text);
  } else if (dir_.isEmpty()) {
    status_->setText(tr("No session folder chosen."));
  } else {
    int damaged = 0;
    for (const auto& l : model_->listings()) damaged += !l.readable;
    QString text =
        tr("%1 of %2 session files in %3").arg(proxy_->rowCount()).arg(all_.size()).arg(dir_);
    if (damaged > 0) text += tr(" (%1 cannot be read)").arg(damaged);
    status_->setText(text);
  }
}

}  // namespace drillcal::ui
