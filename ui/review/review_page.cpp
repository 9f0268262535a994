#include "ui/review/review_page.h"

#include "core/session/session_reader.h"
#include "ui/review/compare_view.h"
#include "ui/review/head_check_view.h"
#include "ui/review/library_panel.h"
#include "ui/review/resolve_panel.h"
#include "ui/review/session_detail_view.h"
#include "ui/review/trend_view.h"

#include <QLabel>
#include <QMessageBox>
#include <QShortcut>
#include <QTabWidget>
#include <QVBoxLayout>

#include <vector>

namespace drillcal::ui {

ReviewPage::ReviewPage(QWidget* parent) : ReviewTab(parent) {
  tabs_ = new QTabWidget(this);
  library_ = new LibraryPanel(tabs_);
  detail_ = new SessionDetailView(tabs_);
  compare_ = new CompareView(tabs_);
  trend_ = new TrendView(tabs_);
  tabs_->addTab(library_, tr("Library (Ctrl+1)"));
  tabs_->addTab(detail_, tr("Session (Ctrl+2)"));
  tabs_->addTab(compare_, tr("Compare (Ctrl+3)"));
  tabs_->addTab(trend_, tr("Trend (Ctrl+4)"));
  head_checks_ = new HeadCheckView(tabs_);
  tabs_->addTab(head_checks_, tr("Head checks (Ctrl+5)"));
  // The page is as wide as the tab shown needs, not as the widest of the five (a QTabWidget's
  // minimum is its largest page's: the session tab made the library scroll sideways at 1280 px):
  // the hidden pages' size policies are Ignored, the shown one has its own.
  std::vector<QSizePolicy> own;
  for (int i = 0; i < tabs_->count(); ++i) own.push_back(tabs_->widget(i)->sizePolicy());
  auto fit = [this, own](int current) {
    for (int i = 0; i < tabs_->count(); ++i)
      tabs_->widget(i)->setSizePolicy(
          i == current ? own[static_cast<std::size_t>(i)]
                       : QSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored));
    tabs_->updateGeometry();
  };
  connect(tabs_, &QTabWidget::currentChanged, this, fit);
  fit(tabs_->currentIndex());
  plant_note_ = new QLabel(this);
  plant_note_->setObjectName(QStringLiteral("PlantNote"));
  plant_note_->setWordWrap(true);
  plant_note_->setStyleSheet(QStringLiteral("background: #e8f0fe; padding: 4px;"));
  plant_note_->hide();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(plant_note_);
  layout->addWidget(tabs_);

  auto shortcut = [&](const QKeySequence& keys, auto slot) {
    auto* s = new QShortcut(keys, this);
    s->setContext(Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, slot);
  };
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_1), [this] { showTab(kLibraryTab); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_2), [this] { showTab(kDetailTab); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_3), [this] { showTab(kCompareTab); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_4), [this] { showTab(kTrendTab); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_5), [this] { showTab(kHeadCheckTab); });
  shortcut(QKeySequence(Qt::Key_F5), [this] { library_->refresh(); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_M), [this] { compareSelected(); });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_R), [this] {
    if (detail_->currentPath().isEmpty()) {
      const QStringList sel = library_->selectedPaths();
      QString error;
      if (sel.isEmpty() || !openSession(sel.front(), &error)) return;
    }
    showTab(kDetailTab);
    detail_->focusResolve();
  });
  shortcut(QKeySequence(Qt::CTRL | Qt::Key_T), [this] {
    const QStringList sel = library_->selectedPaths();
    showTrendOf(tabs_->currentIndex() == kLibraryTab && !sel.isEmpty() ? sel.front()
                                                                       : detail_->currentPath());
  });

  connect(library_, &LibraryPanel::openRequested, this, [this](const QString& path) {
    QString error;
    if (!openSession(path, &error))
      QMessageBox::warning(this, tr("Session cannot be opened"), error);
  });
  connect(library_, &LibraryPanel::compareRequested, this,
          [this](const QString& a, const QString& b) {
            QString error;
            compareSessions(a, b, &error);
          });
  connect(library_, &LibraryPanel::trendRequested, this, &ReviewPage::showTrendOf);
  connect(detail_, &SessionDetailView::resultAdded, library_, &LibraryPanel::refresh);
  connect(library_, &LibraryPanel::listingChanged, this, &ReviewPage::refreshChoosers);
}

void ReviewPage::setLibraryDirectory(const QString& dir) { library_->setDirectory(dir); }

void ReviewPage::setPlantDatabase(const QString& uri, const QString& cache_root) {
  library_->setPlantDatabase(uri, cache_root);
}

void ReviewPage::refreshChoosers() {
  compare_->setSessions(library_->allSessions());
  trend_->setSessions(library_->allSessions());
  const QString folder = library_->listedFolder();
  if (!folder.isEmpty() || library_->source() == LibrarySource::kFolder)
    head_checks_->setDirectory(folder.isEmpty() ? library_->directory() : folder);
}

void ReviewPage::showPlantNote(const QStringList& paths) {
  QStringList notes;
  for (const QString& p : paths) {
    const QString n = library_->plantNote(p);
    if (!n.isEmpty() && !notes.contains(n)) notes << n;
  }
  plant_note_->setText(notes.join(QLatin1Char('\n')));
  plant_note_->setVisible(!notes.isEmpty());
}

bool ReviewPage::openSession(const QString& path, QString* error) {
  if (!detail_->openSession(path, error)) return false;
  showPlantNote({path});
  // A copy from the plant database is read-only, also for a user whom the file system would
  // let write it (root): a re-solve belongs into the session file on the PC that made it.
  if (const PlantCopy* copy = library_->plantCopy(path))
    detail_->resolvePanel()->setReadOnly(
        tr("This session was opened from the plant database (read-only copy): a re-solve cannot "
           "be stored into it. To re-solve, open the session file on the PC that made it (%1: "
           "%2).")
            .arg(copy->source_host, copy->source_path));
  showTab(kDetailTab);
  emit sessionOpened(path);
  return true;
}

bool ReviewPage::compareSessions(const QString& a, const QString& b, QString* error) {
  showTab(kCompareTab);
  showPlantNote({a, b});
  return compare_->compare(a, b, error);
}

void ReviewPage::compareSelected() {
  const QStringList sel = library_->selectedPathsByDate();
  QString error;
  if (sel.size() == 2)
    compareSessions(sel[0], sel[1], &error);
  else
    showTab(kCompareTab);
}

bool ReviewPage::showTrendOf(const QString& path) {
  showTab(kTrendTab);
  if (path.isEmpty()) return false;
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return false;
  auto s = (*reader)->Session();
  if (!s) return false;
  return trend_->showTrend(QString::fromStdString(s->metadata.cell),
                           QString::fromStdString(s->metadata.workpiece));
}

void ReviewPage::showTab(Tab tab) { tabs_->setCurrentIndex(static_cast<int>(tab)); }

}  // namespace drillcal::ui
