#include "ui/review/session_detail_view.h"

#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "core/workflow/cell_config.h"
#include "ui/camera_view.h"
#include "ui/laser_fit_plot.h"
#include "ui/review/resolve_panel.h"
#include "ui/review/result_html.h"
#include "ui/review/review_data.h"

#include "i18n/language.h"
#include "report/session_report.h"
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <opencv2/core.hpp>

#include <map>

namespace drillcal::ui {

using namespace review;  // NOLINT: the review helpers

using session::Step;

namespace {

// The clock a stored cycle time was taken on, for people.
QString ClockText(const std::string& clock) {
  if (clock == "modelled") return QObject::tr("modelled by the virtual cell");
  if (clock == "wall") return QObject::tr("measured wall time");
  if (clock == "mixed") return QObject::tr("modelled and measured steps mixed");
  return QString::fromStdString(clock).toHtmlEscaped();
}

// A step's stored cycle time (and each datum hole's in base detection), as stored.
QString CycleTimeHtml(session::Step step, const workflow::SessionTimes& times) {
  const auto it = times.steps.find(step);
  if (it == times.steps.end()) return QObject::tr("<p><b>Cycle time</b>: not recorded.</p>");
  const workflow::StepTime& t = it->second;
  QString html = QObject::tr("<p><b>Cycle time</b>: %1 s (%2).</p>")
                     .arg(t.duration_s, 0, 'f', 1)
                     .arg(ClockText(t.clock));
  if (t.holes.empty()) return html;
  html += QObject::tr(
      "<table cellpadding='2'><tr><th align='left'>datum hole</th>"
      "<th align='left'>observation</th><th align='right'>time s</th></tr>");
  for (const workflow::HoleTime& h : t.holes) {
    html += QStringLiteral("<tr><td>%1</td><td>#%2</td><td align='right'>%3</td></tr>")
                .arg(QString::fromStdString(h.id).toHtmlEscaped())
                .arg(h.measurement_id)
                .arg(h.duration_s, 0, 'f', 1);
  }
  html += QObject::tr(
              "<tr><td>after the last hole</td><td></td><td align='right'>%1</td></tr>"
              "</table>")
              .arg(t.after_last_hole_s, 0, 'f', 1);
  return html;
}

}  // namespace

namespace {

// A zoned session (issue 15 item 6): the newest stored result of every zone and method, in the
// zones' order (the zone as the result's options name it); empty when no result is of a zone.
QString ZoneOverviewHtml(const std::vector<session::ResultRecord>& results) {
  struct Zone {
    QString name;
    int base_index = 0;
    std::map<std::string, const session::ResultRecord*> newest;  // per method
  };
  std::map<int, Zone> zones;
  for (const session::ResultRecord& r : results) {
    if (r.step != Step::kBaseDetection || !r.options.is_object()) continue;
    const auto z = r.options.find("zone");
    if (z == r.options.end() || !z->is_object() || !z->contains("index") || !z->contains("name") ||
        !(*z)["index"].is_number_integer() || !(*z)["name"].is_string())
      continue;
    Zone& zone = zones[(*z)["index"].get<int>()];
    zone.name = QString::fromStdString((*z)["name"].get<std::string>());
    if (z->contains("base_index") && (*z)["base_index"].is_number_integer())
      zone.base_index = (*z)["base_index"].get<int>();
    const session::ResultRecord*& newest = zone.newest[r.method];
    if (newest == nullptr || r.id > newest->id) newest = &r;
  }
  if (zones.empty()) return {};
  QString html = SessionDetailView::tr(
      "<p><b>Compensation zones</b>: the newest result of every zone (each its own frame and "
      "base)</p><table cellpadding='2'><tr><th align='left'>Zone</th><th>Base</th>"
      "<th>Method</th><th>Verdict</th><th>Result</th><th>Stored</th></tr>");
  for (const auto& [index, zone] : zones) {
    for (const auto& [method, r] : zone.newest)
      html += QStringLiteral(
                  "<tr><td>%1</td><td>BASE_DATA[%2]</td><td>%3</td><td>%4</td><td>%5</td>"
                  "<td>%6</td></tr>")
                  .arg(zone.name.toHtmlEscaped())
                  .arg(zone.base_index)
                  .arg(QString::fromStdString(method).toHtmlEscaped(), VerdictBadgeHtml(r->verdict))
                  .arg(r->id)
                  .arg(QString::fromStdString(r->created_utc).toHtmlEscaped());
  }
  return html + QStringLiteral("</table>");
}

QTableWidgetItem* Item(const QString& text) {
  auto* i = new QTableWidgetItem(text);
  i->setFlags(i->flags() & ~Qt::ItemIsEditable);
  return i;
}

// A decoded PNG as an 8-bit grey (or BGR) cv::Mat that owns a copy of the pixels.
cv::Mat MatFromImage(const QImage& image) {
  if (image.isNull()) return {};
  if (image.format() == QImage::Format_Grayscale8 || image.allGray()) {
    const QImage g = image.convertToFormat(QImage::Format_Grayscale8);
    cv::Mat m(g.height(), g.width(), CV_8UC1, const_cast<uchar*>(g.constBits()),
              static_cast<std::size_t>(g.bytesPerLine()));
    return m.clone();
  }
  const QImage c = image.convertToFormat(QImage::Format_BGR888);
  cv::Mat m(c.height(), c.width(), CV_8UC3, const_cast<uchar*>(c.constBits()),
            static_cast<std::size_t>(c.bytesPerLine()));
  return m.clone();
}

}  // namespace

SessionDetailView::SessionDetailView(QWidget* parent) : ReviewTab(parent) {
  header_ = new QLabel(tr("No session open."), this);
  header_->setWordWrap(true);
  header_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  steps_ = new QListWidget(this);
  steps_->setMinimumWidth(150);
  steps_->setMaximumWidth(230);  // the rest for the image and the results
  steps_->setWordWrap(true);
  steps_->setSpacing(2);
  thumbs_ = new QListWidget(this);
  thumbs_->setViewMode(QListView::IconMode);
  thumbs_->setFlow(QListView::LeftToRight);
  thumbs_->setWrapping(false);
  thumbs_->setIconSize(QSize(160, 120));
  thumbs_->setMovement(QListView::Static);
  thumbs_->setFixedHeight(180);
  thumbs_->setSpacing(4);
  image_ = new CameraView(this);
  // Small enough for the session view at 1280x800 (in German too); the splitter gives it more.
  image_->setMinimumSize(200, 150);
  laser_ = new LaserFitPlot(this);
  laser_->hide();
  image_caption_ = new QLabel(this);
  image_caption_->setWordWrap(true);
  image_caption_->setMinimumWidth(120);
  results_ = new QTextBrowser(this);
  results_->setOpenLinks(false);
  side_ = new QTableWidget(this);
  side_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Compact rows, at least three of them above the re-solve panel.
  side_->verticalHeader()->setDefaultSectionSize(side_->fontMetrics().height() + 6);
  // (the header about as high as a row, a horizontal scroll bar, the frame)
  side_->setMinimumHeight(4 * side_->verticalHeader()->defaultSectionSize() +
                          side_->style()->pixelMetric(QStyle::PM_ScrollBarExtent) +
                          2 * side_->frameWidth());
  audit_ = new QTableWidget(this);
  audit_->setColumnCount(4);
  audit_->setHorizontalHeaderLabels({tr("When (UTC)"), tr("Who"), tr("Step"), tr("What")});
  audit_->horizontalHeader()->setStretchLastSection(true);
  audit_->verticalHeader()->hide();
  audit_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  audit_->setWordWrap(true);
  resolve_ = new ResolvePanel(this);
  report_button_ = new QPushButton(tr("Report (PDF)..."), this);
  report_button_->setToolTip(tr("The session report as a PDF, from the session file alone"));
  report_button_->setEnabled(false);
  report_status_ = new QLabel(this);
  report_status_->setWordWrap(true);
  report_status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  report_status_->hide();

  auto* base_page = new QWidget(this);
  auto* base_layout = new QVBoxLayout(base_page);
  base_layout->addWidget(side_, 1);
  base_layout->addWidget(resolve_);
  tabs_ = new QTabWidget(this);
  tabs_->addTab(results_, tr("Results and diagnostics"));
  tabs_->addTab(base_page, tr("Base detection: results side by side, re-solve"));
  tabs_->addTab(audit_, tr("Audit log"));

  auto* image_column = new QWidget(this);
  auto* image_layout = new QVBoxLayout(image_column);
  image_layout->setContentsMargins(0, 0, 0, 0);
  image_layout->addWidget(thumbs_);
  image_layout->addWidget(image_, 1);
  image_layout->addWidget(laser_, 1);
  image_layout->addWidget(image_caption_);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(image_column);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);

  auto* left = new QVBoxLayout;
  auto* steps_label = new QLabel(tr("S&teps"), this);
  steps_label->setBuddy(steps_);
  left->addWidget(steps_label);
  left->addWidget(steps_, 1);
  auto* body = new QHBoxLayout;
  body->addLayout(left);
  body->addWidget(split, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);  // the review's tab frame is margin enough
  layout->setSpacing(4);
  auto* top = new QHBoxLayout;
  top->addWidget(header_, 1);
  top->addWidget(report_button_, 0, Qt::AlignTop);
  layout->addLayout(top);
  layout->addWidget(report_status_);
  layout->addLayout(body, 1);

  setTabOrder(steps_, thumbs_);
  setTabOrder(thumbs_, image_);
  setTabOrder(image_, tabs_);

  connect(report_button_, &QPushButton::clicked, this, [this] {
    const QString suggested = SuggestedReportPath(path_);
    const QString out =
        report_chooser_ ? report_chooser_(suggested) : AskReportPath(this, suggested);
    if (!out.isEmpty()) writeReport(out, nullptr);
  });
  connect(steps_, &QListWidget::currentRowChanged, this, &SessionDetailView::showStep);
  connect(thumbs_, &QListWidget::currentRowChanged, this, [this](int row) { showImage(row); });
  connect(resolve_, &ResolvePanel::resolved, this, [this](const QString& path, qint64 id) {
    highlight_result_ = id;
    const int row = steps_->currentRow();
    QString error;
    if (openSession(path, &error)) {
      steps_->setCurrentRow(row);
      tabs_->setCurrentIndex(1);
    }
    emit resultAdded(path, id);
  });
}

QString SessionDetailView::SuggestedReportPath(const QString& session_path) {
  const QFileInfo session(session_path);
  return session.dir().filePath(session.completeBaseName() + "_report.pdf");
}

QString SessionDetailView::AskReportPath(QWidget* parent, const QString& suggested) {
  return QFileDialog::getSaveFileName(parent, tr("Session report (PDF)"), suggested,
                                      tr("PDF documents (*.pdf)"));
}

bool SessionDetailView::writeReport(const QString& pdf_path, QString* error) {
  report_status_->show();
  auto written = report::WriteSessionReport(path_.toStdString(), pdf_path.toStdString());
  if (!written) {
    const QString why = i18n::CoreText(written.error().message);
    if (error) *error = why;
    report_status_->setText(tr("The report was not written: %1").arg(why.toHtmlEscaped()));
    return false;
  }
  report_status_->setText(
      tr("Report written to %1 (%2 pages).").arg(pdf_path.toHtmlEscaped()).arg(written->pages));
  return true;
}

bool SessionDetailView::openSession(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    header_->setText(tr("<b>%1</b> cannot be shown: %2")
                         .arg(QFileInfo(path).fileName().toHtmlEscaped(), why.toHtmlEscaped()));
    return false;
  };
  auto all = session::SessionReader::ReadAll(path.toStdString());
  if (!all) return fail(i18n::CoreText(all.error().message));
  if (path != path_) highlight_result_.reset();
  path_ = path;
  report_button_->setEnabled(true);
  report_status_->hide();
  measurements_ = all->measurements;
  all_results_ = all->results;
  times_ = workflow::StoredSessionTimes(all->audit);
  const auto& m = all->session.metadata;
  header_->setText(tr("<b>%1</b> &middot; cell <b>%2</b> &middot; workpiece <b>%3</b> &middot; "
                      "operator %4 &middot; created %5 &middot; drillcal %6<br>%7 &middot; %8"
                      "<br>%9")
                       .arg(QFileInfo(path).fileName().toHtmlEscaped(),
                            QString::fromStdString(m.cell).toHtmlEscaped(),
                            QString::fromStdString(m.workpiece).toHtmlEscaped(),
                            QString::fromStdString(m.operator_name).toHtmlEscaped(),
                            QString::fromStdString(m.created_utc),
                            QString::fromStdString(m.software_version).toHtmlEscaped(),
                            i18n::CoreText(all->resume.message).toHtmlEscaped(),
                            QString::fromStdString(all->session.uuid))
                       .arg(times_.steps.empty() ? tr("cycle time not recorded")
                                                 : tr("cycle time %1 s of the recorded steps (%2)")
                                                       .arg(times_.total_s, 0, 'f', 1)
                                                       .arg(ClockText(times_.clock))));

  // Scales for the drawn hole circles: the calibration the session used.
  px_per_mm_ = 0;
  datum_diameter_mm_ = 0;
  plate_diameter_mm_ = 0;
  for (const auto& r : all_results_) {
    if (r.step == Step::kPositionCalibration && r.summary.contains("scale")) {
      auto sc = codec::FromJson<PlateScaleSummary>(r.summary["scale"], "scale");
      if (sc) px_per_mm_ = sc->px_per_mm;
    }
  }
  for (const auto& x : measurements_) {
    if (x.kind == session::kinds::kHeadCalibration) {
      auto snap = codec::FromJson<session::HeadCalibrationSnapshot>(x.payload, "head");
      if (snap) px_per_mm_ = snap->calibration.px_per_mm;
    } else if (x.kind == session::kinds::kPlateImage) {
      auto cap = codec::FromJson<session::PlateCapture>(x.payload, "plate image");
      if (cap) plate_diameter_mm_ = cap->plate.hole_diameter_mm;
    }
  }
  if (m.device_config.is_object() && m.device_config.contains("cell_config")) {
    auto cfg = workflow::CellConfigFromJson(m.device_config["cell_config"]);
    if (cfg) {
      datum_diameter_mm_ = cfg->datum_hole_diameter_mm;
      if (plate_diameter_mm_ <= 0) plate_diameter_mm_ = cfg->plate.hole_diameter_mm;
    }
  }

  // Steps: planned ones in order, with their state and newest verdict.
  steps_order_ = m.planned_steps.empty() ? session::AllSteps() : m.planned_steps;
  {
    const QSignalBlocker block(steps_);
    steps_->clear();
    for (Step st : steps_order_) {
      int n = 0, images = 0;
      for (const auto& x : measurements_) {
        n += x.step == st;
        images += x.step == st && x.image_bytes > 0;
      }
      QString state = tr("not started");
      for (const auto& e : all->step_events)
        if (e.step == st) state = e.completed ? tr("completed") : tr("started");
      std::optional<Verdict> verdict;
      for (const auto& r : all_results_)
        if (r.step == st) verdict = r.verdict;
      QString text = StepTitle(st);
      if (verdict) text += QStringLiteral(": ") + VerdictText(*verdict);
      text += QStringLiteral("\n   ") +
              tr("%1 \u00b7 %2 meas. \u00b7 %3 img.").arg(state).arg(n).arg(images);
      if (const auto t = times_.steps.find(st); t != times_.steps.end())
        text += QStringLiteral(" \u00b7 ") + tr("%1 s").arg(t->second.duration_s, 0, 'f', 1);
      auto* item = new QListWidgetItem(text, steps_);
      if (verdict) {
        item->setBackground(VerdictBackground(*verdict));
        item->setForeground(Qt::black);
      }
    }
  }
  fillAudit(all->audit);
  resolve_->setSession(path);
  fillSideBySide();
  steps_->setCurrentRow(0);
  showStep(0);
  return true;
}

void SessionDetailView::fillAudit(const std::vector<session::AuditRecord>& audit) {
  audit_->setRowCount(static_cast<int>(audit.size()));
  for (std::size_t i = 0; i < audit.size(); ++i) {
    const auto& a = audit[i];
    const int r = static_cast<int>(i);
    audit_->setItem(r, 0, Item(QString::fromStdString(a.at_utc)));
    audit_->setItem(r, 1, Item(QString::fromStdString(a.who)));
    audit_->setItem(r, 2, Item(a.step ? StepTitle(*a.step) : QStringLiteral("-")));
    audit_->setItem(r, 3, Item(i18n::CoreText(a.what)));
  }
  audit_->resizeColumnsToContents();
  audit_->horizontalHeader()->setStretchLastSection(true);
}

void SessionDetailView::fillSideBySide() {
  std::vector<const session::ResultRecord*> base;
  for (const auto& r : all_results_)
    if (r.step == Step::kBaseDetection) base.push_back(&r);
  const QStringList rows = {
      tr("X (mm)"),  tr("Y (mm)"),       tr("Z (mm)"),       tr("A (deg)"),        tr("B (deg)"),
      tr("C (deg)"), tr("fit RMS (mm)"), tr("fit max (mm)"), tr("check max (mm)"), tr("fit holes"),
      tr("verdict"), tr("by"),           tr("re-solves")};
  side_->clear();
  side_->setRowCount(rows.size());
  side_->setColumnCount(static_cast<int>(base.size()));
  side_->setVerticalHeaderLabels(rows);
  for (int c = 0; c < static_cast<int>(base.size()); ++c) {
    const auto& r = *base[static_cast<std::size_t>(c)];
    side_->setHorizontalHeaderItem(
        c, new QTableWidgetItem(tr("#%1 %2").arg(r.id).arg(QString::fromStdString(r.method))));
    auto s = codec::FromJson<BaseDetectionSummary>(r.summary, "base detection");
    QStringList v;
    if (s) {
      const XyzAbc f = XyzAbcFromRigid(s->actual_from_nominal);
      v << QString::number(f.x, 'f', 4) << QString::number(f.y, 'f', 4)
        << QString::number(f.z, 'f', 4) << QString::number(f.a, 'f', 6)
        << QString::number(f.b, 'f', 6) << QString::number(f.c, 'f', 6)
        << QString::number(s->rms_mm, 'f', 4) << QString::number(s->max_mm, 'f', 4)
        << (s->check_residuals.empty() ? QStringLiteral("-")
                                       : QString::number(s->check_max_mm, 'f', 4));
      QStringList ids;
      for (const auto& id : s->fit_ids) ids << QString::fromStdString(id);
      v << ids.join(QStringLiteral(" "));
    } else {
      for (int i = 0; i < 10; ++i) v << tr("unreadable");
    }
    v << VerdictText(r.verdict) << QString::fromStdString(r.created_by)
      << (r.derived_from ? QStringLiteral("#%1").arg(*r.derived_from) : QStringLiteral("-"));
    for (int i = 0; i < v.size(); ++i) {
      auto* item = Item(v[i]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (i == 10) item->setBackground(VerdictBackground(r.verdict));
      if (highlight_result_ && *highlight_result_ == r.id) {
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      side_->setItem(i, c, item);
    }
  }
  side_->resizeColumnsToContents();
}

std::optional<Step> SessionDetailView::currentStep() const {
  const int row = steps_->currentRow();
  if (row < 0 || row >= static_cast<int>(steps_order_.size())) return std::nullopt;
  return steps_order_[static_cast<std::size_t>(row)];
}

bool SessionDetailView::selectStep(Step step) {
  for (std::size_t i = 0; i < steps_order_.size(); ++i) {
    if (steps_order_[i] == step) {
      steps_->setCurrentRow(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

void SessionDetailView::showStep(int row) {
  images_.clear();
  step_results_.clear();
  {
    const QSignalBlocker block(thumbs_);
    thumbs_->clear();
  }
  image_->showStill(CameraFrame{});
  image_->setOverlays({});
  image_caption_->clear();
  if (row < 0 || row >= static_cast<int>(steps_order_.size())) {
    results_->clear();
    return;
  }
  const Step st = steps_order_[static_cast<std::size_t>(row)];
  auto reader = session::SessionReader::Open(path_.toStdString());
  for (const auto& x : measurements_) {
    if (x.step != st || x.image_bytes <= 0) continue;
    StepImage im;
    im.measurement_id = x.id;
    im.kind = x.kind;
    im.payload = x.payload;
    QString what = QString::fromStdString(x.kind);
    if (x.kind == session::kinds::kHoleObservation)
      what = QString::fromStdString(x.payload.value("hole_id", std::string("hole")));
    if (x.kind == session::kinds::kDirectionImage) {
      what = tr("move %1 %2")
                 .arg(x.payload.value("move_index", 0))
                 .arg(x.payload.value("after", false) ? tr("after") : tr("before"));
    }
    im.caption = tr("#%1 %2").arg(x.id).arg(what);
    QIcon icon;
    if (reader) {
      auto png = (*reader)->Image(x.id);
      if (png && !png->empty()) {
        QImage full;
        full.loadFromData(png->data(), static_cast<int>(png->size()), "PNG");
        if (!full.isNull())
          icon = QIcon(QPixmap::fromImage(
              full.scaled(thumbs_->iconSize(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
      }
    }
    auto* item = new QListWidgetItem(icon, im.caption, thumbs_);
    item->setToolTip(QString::fromStdString(x.captured_utc));
    images_.push_back(std::move(im));
  }
  thumbs_->setVisible(!images_.empty());
  image_->setVisible(!images_.empty());
  laser_->setVisible(st == Step::kLaserCalibration);
  if (st == Step::kLaserCalibration) {
    // The gauge readings as stored, with the stored fit (LaserFitPlot draws, fits nothing).
    std::vector<double> heights, readings;
    for (const auto& x : measurements_) {
      if (x.step != st || x.kind != session::kinds::kLaserGauge) continue;
      auto g = codec::FromJson<session::LaserGaugeReading>(x.payload, "laser gauge");
      if (!g) continue;
      heights.push_back(g->gauge_height_mm);
      readings.push_back(g->reading_mm);
    }
    std::optional<LaserCalibrationSummary> fit;
    for (const auto& r : all_results_) {
      if (r.step != st) continue;
      auto f = codec::FromJson<LaserCalibrationSummary>(r.summary, "laser calibration");
      if (f) fit = *f;
    }
    laser_->setData(heights, readings, fit);
    image_caption_->setText(tr("%1 gauge readings and the stored fit.").arg(heights.size()));
  } else if (images_.empty()) {
    image_caption_->setText(tr("This step stores no images."));
  }

  QString html = st == Step::kBaseDetection ? ZoneOverviewHtml(all_results_) : QString();
  for (const auto& r : all_results_) {
    if (r.step != st) continue;
    step_results_.push_back(r);
    if (!html.isEmpty()) html += QStringLiteral("<hr>");
    html += ResultHtml(r);
  }
  if (html.isEmpty()) html = tr("<p>This step has no stored result.</p>");
  html += QStringLiteral("<hr>") + CycleTimeHtml(st, times_);
  // Raw measurements without an image (laser readings, snapshots), briefly.
  QString raw;
  for (const auto& x : measurements_) {
    if (x.step != st || x.image_bytes > 0) continue;
    raw += QStringLiteral("<tr><td>%1</td><td>%2</td><td><code>%3</code></td></tr>")
               .arg(x.id)
               .arg(QString::fromStdString(x.kind).toHtmlEscaped(),
                    QString::fromStdString(x.payload.dump()).left(160).toHtmlEscaped());
  }
  if (!raw.isEmpty()) {
    html += QStringLiteral(
                "<hr><p><b>Raw measurements without image</b></p><table "
                "cellpadding='2'>") +
            raw + QStringLiteral("</table>");
  }
  results_->setHtml(html);
  tabs_->setTabEnabled(1, st == Step::kBaseDetection);
  if (!images_.empty()) thumbs_->setCurrentRow(0);
}

int SessionDetailView::imageCount() const { return static_cast<int>(images_.size()); }

bool SessionDetailView::showImage(int index) {
  if (index < 0 || index >= static_cast<int>(images_.size())) return false;
  const StepImage& im = images_[static_cast<std::size_t>(index)];
  auto reader = session::SessionReader::Open(path_.toStdString());
  if (!reader) return false;
  auto png = (*reader)->Image(im.measurement_id);
  if (!png || png->empty()) return false;
  QImage full;
  full.loadFromData(png->data(), static_cast<int>(png->size()), "PNG");
  CameraFrame frame;
  frame.image = MatFromImage(full);
  frame.sequence = static_cast<std::uint64_t>(im.measurement_id);
  // The hole centres the step stored for this image, drawn at the nominal hole size.
  auto add = [&](const std::string& id, const Eigen::Vector2d& px, double diameter_mm) {
    HoleOverlay o;
    o.centre_px = QPointF(px.x(), px.y());
    const double r = px_per_mm_ > 0 && diameter_mm > 0 ? 0.5 * diameter_mm * px_per_mm_ : 20.0;
    o.semi_axes_px = QSizeF(r, r);
    o.id = QString::fromStdString(id);
    frame.holes.push_back(o);
  };
  QString caption = im.caption;
  if (im.kind == session::kinds::kPlateImage) {
    auto cap = codec::FromJson<session::PlateCapture>(im.payload, "plate image");
    if (cap) {
      for (const auto& [id, px] : cap->holes) add(id, px, plate_diameter_mm_);
      caption += tr(": %1 plate holes identified, pose %2")
                     .arg(cap->holes.size())
                     .arg(QString::fromStdString(FormatXyzAbc(cap->base_from_tool, 2)));
    }
  } else if (im.kind == session::kinds::kDirectionImage) {
    auto cap = codec::FromJson<session::DirectionCapture>(im.payload, "direction image");
    if (cap) {
      for (const auto& [id, px] : cap->holes) add(id, px, plate_diameter_mm_);
      caption += tr(": %1 holes, pose %2")
                     .arg(cap->holes.size())
                     .arg(QString::fromStdString(FormatXyzAbc(cap->base_from_tool, 2)));
    }
  } else if (im.kind == session::kinds::kHoleObservation) {
    auto cap = codec::FromJson<session::HoleCapture>(im.payload, "hole observation");
    if (cap) {
      add(cap->hole_id, cap->observation.pixel, datum_diameter_mm_);
      caption += tr(": centre (%1, %2) px, laser %3 mm, pose %4")
                     .arg(cap->observation.pixel.x(), 0, 'f', 2)
                     .arg(cap->observation.pixel.y(), 0, 'f', 2)
                     .arg(cap->observation.laser_mm, 0, 'f', 3)
                     .arg(QString::fromStdString(FormatXyzAbc(cap->observation.base_from_tool, 2)));
    }
  }
  image_caption_->setText(caption);
  // A stored image: a still (the info strip said "camera 0.0 fps, shown 3.9 fps" while the
  // operator stepped through the images).
  image_->showStill(frame);
  image_->fitToWindow();
  if (thumbs_->currentRow() != index) {
    const QSignalBlocker block(thumbs_);
    thumbs_->setCurrentRow(index);
  }
  return true;
}

void SessionDetailView::focusResolve() {
  selectStep(Step::kBaseDetection);
  tabs_->setCurrentIndex(1);
  resolve_->methodCombo()->setFocus();
}

}  // namespace drillcal::ui
