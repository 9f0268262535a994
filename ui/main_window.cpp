#include "ui/main_window.h"

#include "core/session/session_types.h"
#include "ui/device_status_bar.h"
#include "ui/plant_publisher.h"
#include "ui/review/review_page.h"
#include "ui/settings_dialog.h"
#include "ui/start_page.h"

#include "i18n/language.h"
#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QVBoxLayout>

namespace drillcal::ui {
namespace {

int Index(WizardStep s) { return static_cast<int>(s); }

QString StepDescription(WizardStep step) {
  switch (step) {
    case WizardStep::kStart:
      return QObject::tr("Start or resume a session.");
    case WizardStep::kPosition:
      return QObject::tr(
          "Find the calibration plate's holes in the camera image to get the pixel scale "
          "and the spindle position.");
    case WizardStep::kDirection:
      return QObject::tr(
          "Move the robot in its tool X and Y and watch the holes move to get the camera angle.");
    case WizardStep::kLaser:
      return QObject::tr(
          "Measure the gauge blocks with the laser to get the beam angle, then zero it.");
    case WizardStep::kBase:
      return QObject::tr("Measure the datum holes of the workpiece to get the compensation frame.");
    case WizardStep::kExport:
      return QObject::tr(
          "Write the corrected base to the robot, read it back, and save the report.");
    case WizardStep::kReview:
      return QObject::tr(
          "Look at saved sessions, compare them and follow the compensation frame over time.");
  }
  return {};
}

QIcon MarkIcon(StepMark mark, qreal dpr) {
  const int size = 16;
  QPixmap pm(QSize(size, size) * dpr);
  pm.setDevicePixelRatio(dpr);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  QColor c;
  switch (mark) {
    case StepMark::kGreen:
      c = QColor(46, 158, 68);
      break;
    case StepMark::kAmber:
      c = QColor(255, 179, 0);
      break;
    case StepMark::kRed:
      c = QColor(198, 40, 40);
      break;
    case StepMark::kNone:
      break;
  }
  if (c.isValid()) {
    p.setBrush(c);
    p.setPen(Qt::NoPen);
  } else {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(150, 150, 150), 1.5));
  }
  p.drawEllipse(QRectF(2, 2, size - 4, size - 4));
  return QIcon(pm);
}

}  // namespace

namespace {
// The step table's entry of a step screen (1-5): its first session step.
const session::StepInfo* InfoOfScreen(WizardStep screen) {
  for (session::Step st : session::AllSteps()) {
    if (session::InfoOf(st).operator_step == Index(screen)) return &session::InfoOf(st);
  }
  return nullptr;  // Start, Review
}
}  // namespace

QString WizardStepTitle(WizardStep step) {
  if (const session::StepInfo* i = InfoOfScreen(step)) {
    return QStringLiteral("%1  %2")
        .arg(i->operator_step)
        .arg(i18n::CoreText(std::string(i->operator_title)));
  }
  return step == WizardStep::kStart ? QObject::tr("Start") : QObject::tr("Review");
}

QString WizardStepSlug(WizardStep step) {
  if (const session::StepInfo* i = InfoOfScreen(step)) return QString::fromLatin1(i->slug);
  return step == WizardStep::kStart ? QStringLiteral("start") : QStringLiteral("review");
}

MainWindow::MainWindow(const AppSettings& settings, QWidget* parent) : QMainWindow(parent) {
  auto* central = new QWidget(this);
  auto* outer = new QVBoxLayout(central);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(0);
  auto* body = new QHBoxLayout;
  body->setContentsMargins(0, 0, 0, 0);
  body->setSpacing(0);

  steps_ = new QListWidget(central);
  steps_->setObjectName(QStringLiteral("StepList"));
  steps_->setFixedWidth(300);
  steps_->setStyleSheet(
      QStringLiteral("#StepList { background: #263238; color: #eceff1; border: none; padding-top: "
                     "12px; outline: 0; }"
                     "#StepList::item { padding: 10px 12px; border: none; }"
                     "#StepList::item:selected { background: #1976d2; color: white; padding: 10px "
                     "12px; border: none; }"
                     "#StepList::item:disabled { color: #78909c; }"));
  QFont list_font = steps_->font();
  list_font.setPointSizeF(list_font.pointSizeF() * 1.15);
  steps_->setFont(list_font);
  steps_->setIconSize(QSize(16, 16));
  steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  for (int i = 0; i < kWizardStepCount; ++i)
    steps_->addItem(WizardStepTitle(static_cast<WizardStep>(i)));
  body->addWidget(steps_);

  auto* right = new QVBoxLayout;
  right->setContentsMargins(20, 14, 20, 10);
  right->setSpacing(10);
  title_ = new QLabel(central);
  QFont title_font = title_->font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.6);
  title_font.setBold(true);
  title_->setFont(title_font);
  title_->setWordWrap(true);
  right->addWidget(title_);
  stack_ = new QStackedWidget(central);
  start_page_ = new StartPage(stack_);
  stack_->addWidget(start_page_);
  for (int i = 1; i < kWizardStepCount; ++i)
    stack_->addWidget(makePlaceholder(static_cast<WizardStep>(i)));
  right->addWidget(stack_, 1);

  auto* nav = new QHBoxLayout;
  next_reason_ = new QLabel(central);
  next_reason_->setStyleSheet(QStringLiteral("color: #8a5a00;"));
  next_reason_->setWordWrap(true);
  // Alt+B / Alt+N are window actions, not button mnemonics: a mnemonic animates a 100 ms click
  // and swallows a second press made during it.
  back_ = new QPushButton(tr("< Back   Alt+B"), central);
  next_ = new QPushButton(tr("Next >   Alt+N"), central);
  back_->setToolTip(tr("Previous step (Alt+B)"));
  next_->setToolTip(tr("Next step (Alt+N)"));
  auto* back_action = new QAction(tr("Back"), this);
  back_action->setShortcut(QKeySequence(Qt::ALT | Qt::Key_B));
  connect(back_action, &QAction::triggered, this, &MainWindow::back);
  addAction(back_action);
  auto* next_action = new QAction(tr("Next"), this);
  next_action->setShortcut(QKeySequence(Qt::ALT | Qt::Key_N));
  connect(next_action, &QAction::triggered, this, &MainWindow::next);
  addAction(next_action);
  for (QPushButton* b : {back_, next_}) {
    b->setMinimumSize(140, 42);
    b->setAutoDefault(false);
  }
  nav->addWidget(next_reason_, 1);
  nav->addWidget(back_);
  nav->addWidget(next_);
  right->addLayout(nav);
  body->addLayout(right, 1);
  outer->addLayout(body, 1);

  status_bar_ = new DeviceStatusBar(central);
  outer->addWidget(status_bar_);
  setCentralWidget(central);

  connect(steps_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != stack_->currentIndex()) goToStep(static_cast<WizardStep>(row));
  });
  connect(back_, &QPushButton::clicked, this, &MainWindow::back);
  connect(next_, &QPushButton::clicked, this, &MainWindow::next);
  buildMenus();
  // The plant library's background publishing; its line appears in a status bar from the first
  // run on (none without a plant database, so the layout stays as it was).
  publisher_ = new PlantPublisher(this);
  connect(publisher_, &PlantPublisher::stateChanged, this, [this](const QString& text) {
    if (text.isEmpty() && plant_state_ == nullptr) return;
    if (plant_state_ == nullptr) {
      plant_state_ = new QLabel(this);
      plant_state_->setObjectName(QStringLiteral("PlantPublishState"));
      statusBar()->addPermanentWidget(plant_state_, 1);
    }
    plant_state_->setText(text);
  });
  applySettings(settings);
  for (int i = 0; i < kWizardStepCount; ++i) refreshStepItem(static_cast<WizardStep>(i));
  steps_->setCurrentRow(0);
  updateNavigation();
  resize(1600, 950);
}

MainWindow::~MainWindow() = default;

QWidget* MainWindow::makePlaceholder(WizardStep step) {
  auto* page = new QWidget(stack_);
  auto* layout = new QVBoxLayout(page);
  auto* text = new QLabel(page);
  text->setWordWrap(true);
  text->setAlignment(Qt::AlignCenter);
  text->setText(
      tr("<p style='font-size:13pt'>%1</p><p style='color:#666'>The guided page for this step is "
         "not part of this build yet.</p>")
          .arg(StepDescription(step).toHtmlEscaped()));
  layout->addStretch(1);
  layout->addWidget(text);
  layout->addStretch(2);
  return page;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* settings = file->addAction(tr("&Settings..."), this, &MainWindow::openSettings);
  settings->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  QAction* test =
      file->addAction(tr("&Test devices..."), this, [this] { emit testDevicesRequested(); });
  test->setObjectName(QStringLiteral("TestDevicesAction"));
  test->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

  QMenu* go = menuBar()->addMenu(tr("&Go"));
  const Qt::Key keys[kWizardStepCount] = {Qt::Key_0, Qt::Key_1, Qt::Key_2, Qt::Key_3,
                                          Qt::Key_4, Qt::Key_5, Qt::Key_6};
  for (int i = 0; i < kWizardStepCount; ++i) {
    const auto step = static_cast<WizardStep>(i);
    QString text = WizardStepTitle(step);
    text.replace(QLatin1Char('&'), QStringLiteral("&&"));
    QAction* a = go->addAction(text, this, [this, step] {
      QListWidgetItem* item = steps_->item(Index(step));
      if (item->flags() & Qt::ItemIsEnabled) goToStep(step);
    });
    a->setShortcut(QKeySequence(Qt::CTRL | keys[i]));
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts"), this, [this] {
    QMessageBox::information(
        this, tr("Keyboard shortcuts"),
        tr("<table cellpadding='3'>"
           "<tr><td><b>Alt+N</b></td><td>next step</td></tr>"
           "<tr><td><b>Alt+B</b></td><td>previous step</td></tr>"
           "<tr><td><b>Ctrl+0</b></td><td>start screen</td></tr>"
           "<tr><td><b>Ctrl+1 .. Ctrl+5</b></td><td>steps 1 to 5</td></tr>"
           "<tr><td><b>Ctrl+6</b></td><td>review</td></tr>"
           "<tr><td><b>Ctrl+M</b></td><td>run the current step (Capture / Measure)</td></tr>"
           "<tr><td><b>Alt+M / Alt+C</b></td><td>motion dialog: move / cancel</td></tr>"
           "<tr><td><b>Ctrl+,</b></td><td>settings</td></tr>"
           "<tr><td><b>Tab / Shift+Tab</b></td><td>next / previous field</td></tr>"
           "<tr><td colspan='2'><i>Camera view:</i> wheel zoom, F fit, 1 actual pixels, +/- zoom, "
           "middle or Space+drag pan, drag ROI, Esc clear ROI</td></tr>"
           "</table>"));
  });
  help->addAction(tr("&About drillcal"), this, [this] {
    QMessageBox::about(
        this, tr("About drillcal"),
        tr("<b>drillcal %1</b><br>Vision-based base detection for robot drilling cells.")
            .arg(QCoreApplication::applicationVersion()));
  });
}

void MainWindow::setStepPage(WizardStep step, QWidget* page) {
  const int i = Index(step);
  QWidget* old = stack_->widget(i);
  const bool current = stack_->currentIndex() == i;
  stack_->insertWidget(i, page);
  stack_->removeWidget(old);
  if (old == start_page_) start_page_ = nullptr;
  old->deleteLater();
  if (current) stack_->setCurrentIndex(i);
  if (step == WizardStep::kReview) applyPlantSettings();
}

void MainWindow::applyPlantSettings() {
  publisher_->setDatabase(settings_.plant_database_uri, settings_.plant_publish_images);
  const QString cache =
      QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/plant");
  if (auto* review = stack_->widget(Index(WizardStep::kReview))->findChild<ReviewPage*>())
    review->setPlantDatabase(settings_.plant_database_uri, cache);
}

QWidget* MainWindow::stepPage(WizardStep step) const { return stack_->widget(Index(step)); }

WizardStep MainWindow::currentStep() const {
  return static_cast<WizardStep>(stack_->currentIndex());
}

void MainWindow::goToStep(WizardStep step) {
  const int i = Index(step);
  if (i < 0 || i >= kWizardStepCount) return;
  if (!(steps_->item(i)->flags() & Qt::ItemIsEnabled)) {
    steps_->setCurrentRow(stack_->currentIndex());
    return;
  }
  const bool changed = stack_->currentIndex() != i;
  stack_->setCurrentIndex(i);
  steps_->setCurrentRow(i);
  updateNavigation();
  if (changed) emit currentStepChanged(step);
}

void MainWindow::next() {
  if (!next_->isEnabled()) return;
  for (int i = stack_->currentIndex() + 1; i < kWizardStepCount; ++i) {
    if (steps_->item(i)->flags() & Qt::ItemIsEnabled) {
      goToStep(static_cast<WizardStep>(i));
      return;
    }
  }
}

void MainWindow::back() {
  for (int i = stack_->currentIndex() - 1; i >= 0; --i) {
    if (steps_->item(i)->flags() & Qt::ItemIsEnabled) {
      goToStep(static_cast<WizardStep>(i));
      return;
    }
  }
}

void MainWindow::setNextEnabled(bool enabled, const QString& reason) {
  next_allowed_ = enabled;
  next_reason_->setText(enabled ? QString() : reason);
  updateNavigation();
}

bool MainWindow::nextEnabled() const { return next_->isEnabled(); }

void MainWindow::setStepEnabled(WizardStep step, bool enabled) {
  QListWidgetItem* item = steps_->item(Index(step));
  item->setFlags(enabled ? (item->flags() | Qt::ItemIsEnabled)
                         : (item->flags() & ~Qt::ItemIsEnabled));
  updateNavigation();
}

bool MainWindow::stepEnabled(WizardStep step) const {
  return (steps_->item(Index(step))->flags() & Qt::ItemIsEnabled) != 0;
}

void MainWindow::setStepMark(WizardStep step, StepMark mark) {
  marks_[static_cast<std::size_t>(Index(step))] = mark;
  refreshStepItem(step);
}

void MainWindow::refreshStepItem(WizardStep step) {
  const StepMark mark = marks_[static_cast<std::size_t>(Index(step))];
  QListWidgetItem* item = steps_->item(Index(step));
  if (step == WizardStep::kStart || step == WizardStep::kReview) {  // not a measuring step
    QPixmap blank(QSize(16, 16) * devicePixelRatioF());             // keeps the titles aligned
    blank.setDevicePixelRatio(devicePixelRatioF());
    blank.fill(Qt::transparent);
    item->setIcon(QIcon(blank));
    return;
  }
  item->setIcon(MarkIcon(mark, devicePixelRatioF()));
}

void MainWindow::updateNavigation() {
  const int i = stack_->currentIndex();
  title_->setText(
      QStringLiteral("%1<br><span style='font-size:11pt; font-weight:normal; color:#555'>%2</span>")
          .arg(WizardStepTitle(currentStep()).toHtmlEscaped(),
               StepDescription(currentStep()).toHtmlEscaped()));
  bool later = false;
  for (int k = i + 1; k < kWizardStepCount; ++k)
    later = later || (steps_->item(k)->flags() & Qt::ItemIsEnabled);
  bool earlier = false;
  for (int k = i - 1; k >= 0; --k)
    earlier = earlier || (steps_->item(k)->flags() & Qt::ItemIsEnabled);
  next_->setEnabled(next_allowed_ && later);
  back_->setEnabled(earlier);
}

void MainWindow::applySettings(const AppSettings& settings) {
  settings_ = settings;
  setWindowTitle(tr("drillcal - %1").arg(settings_.cell_name));
  const std::pair<DeviceKind, const QString*> devices[] = {
      {DeviceKind::kRobot, &settings_.robot_address},
      {DeviceKind::kCamera, &settings_.camera_address},
      {DeviceKind::kLaser, &settings_.laser_address}};
  for (const auto& [kind, address] : devices) {
    DeviceStatus s = status_bar_->status(kind);
    if (s.address != *address) {
      // Another device: nothing is known of it until it has answered.
      s.state = DeviceState::kNotConnected;
      s.detail = tr("not contacted yet (a session start contacts it)");
    }
    s.address = *address;
    s.simulated = IsVirtualAddress(*address);
    status_bar_->setStatus(kind, s);
  }
  if (start_page_ != nullptr) start_page_->setCells({settings_.cell_name}, settings_.cell_name);
  applyPlantSettings();
}

void MainWindow::openSettings() {
  SettingsDialog dialog(settings_, this);
  dialog.setSignInHandler(sign_in_handler_);
  if (dialog.exec() != QDialog::Accepted) return;
  const auto changes = dialog.toleranceChanges();
  if (!changes.empty()) {
    // The dialog accepts changed tolerances only with an engineer's sign-in; the change is
    // recorded (who, old -> new) before anything is saved.
    if (!dialog.toleranceSigner()) return;
    QString error;
    if (!AppendToleranceLog(ToleranceLogPath(), *dialog.toleranceSigner(), changes, &error)) {
      QMessageBox::warning(
          this, tr("Tolerances not changed"),
          tr("The change could not be recorded, so it was not applied: %1").arg(error));
      return;
    }
  }
  QSettings store;
  SaveSettings(dialog.settings(), store);
  applySettings(dialog.settings());
  if (!changes.empty())
    emit tolerancesChanged(*dialog.toleranceSigner(), DescribeToleranceChanges(changes), changes);
  emit settingsChanged(settings_);
}

}  // namespace drillcal::ui
