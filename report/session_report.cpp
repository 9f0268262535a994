#include "report/session_report.h"

#include "core/session/session_reader.h"
#include "drillcal/version.h"

#include "i18n/language.h"
#include "report/report_content.h"
#include "report/report_graphics.h"
#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>

#include <algorithm>
#include <cmath>

namespace drillcal::report {
namespace {

// The report's own texts (its layout: headings, labels) have the context "SessionReport".
struct SessionReport {
  Q_DECLARE_TR_FUNCTIONS(SessionReport)
};

// Data as it is stored (names, ids, numbers, paths).
QString H(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }
// A text of the report's content or of the core (a title, a reason, a table header) in the
// installed language (i18n/language.h; English when none is).
QString T(const std::string& s) { return i18n::CoreText(s).toHtmlEscaped(); }

QString VerdictWord(const std::string& v) {
  if (v == "green") return SessionReport::tr("green");
  if (v == "amber") return SessionReport::tr("amber");
  if (v == "red") return SessionReport::tr("red");
  return T(v);
}

QString VerdictHtml(const std::string& v) {
  if (v.empty()) return "–";
  const char* colour = v == "green" ? "#1b7f3b" : v == "amber" ? "#a05f00" : "#b00020";
  return QString("<b><span style=\"color:%1\">%2</span></b>").arg(colour, VerdictWord(v));
}

QString TableHtml(const Table& t, bool small = true) {
  QString out;
  if (!t.caption.empty()) out += "<p class=\"caption\"><b>" + T(t.caption) + "</b></p>";
  out += QString("<table class=\"%1\" width=\"100%\" cellspacing=\"0\" cellpadding=\"3\">")
             .arg(small ? "grid small" : "grid");
  out += "<tr>";
  for (const auto& h : t.header) out += "<th align=\"left\">" + T(h) + "</th>";
  out += "</tr>";
  for (const auto& row : t.rows) {
    out += "<tr>";
    // A cell is a value, a name or a stored English text (a step, a status, an audit entry):
    // the catalogue translates the texts and leaves the rest as it is.
    for (const auto& cell : row) out += "<td>" + T(cell) + "</td>";
    out += "</tr>";
  }
  return out + "</table>";
}

QString QuantitiesHtml(const std::vector<Quantity>& q) {
  if (q.empty()) return {};
  QString out = QString(
                    "<table class=\"grid\" cellspacing=\"0\" cellpadding=\"3\"><tr><th "
                    "align=\"left\">%1</th><th align=\"right\">%2</th><th align=\"right\">± "
                    "1σ</th><th align=\"left\">%3</th></tr>")
                    .arg(SessionReport::tr("quantity"), SessionReport::tr("value"),
                         SessionReport::tr("unit"));
  for (const auto& x : q) {
    out += "<tr><td>" + T(x.name) + "</td><td align=\"right\">" + H(x.value) +
           "</td><td align=\"right\">" + (x.uncertainty.empty() ? "–" : H(x.uncertainty)) +
           "</td><td>" + H(x.unit) + "</td></tr>";
  }
  return out + "</table>";
}

// Two figures side by side (images or plots), each `width` device pixels wide.
QString FiguresHtml(const std::vector<std::pair<QString, QString>>& figures, int width,
                    int height) {
  QString out = "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"4\">";
  for (size_t i = 0; i < figures.size(); i += 2) {
    out += "<tr>";
    for (size_t k = i; k < std::min(i + 2, figures.size()); ++k) {
      out += QString(
                 "<td valign=\"top\"><img src=\"%1\" width=\"%2\" height=\"%3\"><br>"
                 "<span class=\"small\">%4</span></td>")
                 .arg(figures[k].first)
                 .arg(width)
                 .arg(height)
                 .arg(figures[k].second);
    }
    out += "</tr>";
  }
  return out + "</table>";
}

struct Layout {
  QTextDocument& doc;
  const session::SessionReader* images;  // null when the file's images cannot be read
  int figure_width = 0;
  int image_count = 0;
  int plot_count = 0;
};

QString SectionHtml(Layout& l, const Section& s) {
  QString out =
      (s.new_page ? "<h2 style=\"page-break-before: always\">" : "<h2>") + T(s.title) + "</h2><p>";
  if (!s.status.empty()) out += SessionReport::tr("status: <b>%1</b>").arg(T(s.status));
  if (!s.verdict.empty())
    out += " &nbsp; " + SessionReport::tr("verdict: %1").arg(VerdictHtml(s.verdict));
  if (!s.result.empty()) out += " &nbsp; (" + T(s.result) + ")";
  out += "</p>";
  if (!s.reasons.empty()) {
    out += "<ul>";
    for (const auto& r : s.reasons) out += "<li>" + T(r) + "</li>";
    out += "</ul>";
  }
  out += QuantitiesHtml(s.quantities);
  for (const auto& n : s.notes) out += "<p class=\"small\">" + T(n) + "</p>";
  for (const auto& t : s.tables) out += TableHtml(t);
  std::vector<std::pair<QString, QString>> plots;
  for (const auto& p : s.plots) {
    const QString url = QString("drillcal://plot/%1").arg(++l.plot_count);
    l.doc.addResource(QTextDocument::ImageResource, QUrl(url), DrawPlot(p));
    plots.push_back({url, T(p.title)});
  }
  if (!plots.empty()) {
    out += FiguresHtml(plots, l.figure_width,
                       static_cast<int>(std::lround(l.figure_width * kPlotAspect)));
  }
  std::vector<std::pair<QString, QString>> figures;
  for (const auto& im : s.images) {
    QString caption = T(im.caption);
    QImage img;
    if (l.images) {
      auto bytes = l.images->Image(im.measurement_id);
      if (bytes && !bytes->empty()) {
        img = QImage::fromData(bytes->data(), static_cast<int>(bytes->size()), "PNG");
      }
    }
    if (img.isNull()) {
      out += "<p class=\"small\">" +
             SessionReport::tr("%1: the stored image cannot be decoded.").arg(caption) + "</p>";
      continue;
    }
    const QString url = QString("drillcal://image/%1").arg(++l.image_count);
    l.doc.addResource(QTextDocument::ImageResource, QUrl(url), DrawOverlay(img, im));
    figures.push_back({url, caption});
  }
  if (!figures.empty()) {
    // The camera's aspect ratio (all images of a session come from one camera).
    const double aspect = 0.75;
    out += FiguresHtml(figures, l.figure_width,
                       static_cast<int>(std::lround(l.figure_width * aspect)));
  }
  return out;
}

QString ReportHtml(Layout& l, const ReportContent& c, const std::string& sha256) {
  QString out =
      "<html><head><style>"
      "h1 { font-size: 16pt; } h2 { font-size: 12pt; margin-top: 14px; }"
      "table.grid { border-collapse: collapse; border: 1px solid #888; }"
      "table.grid td, table.grid th { border: 1px solid #aaa; }"
      "th { background-color: #e8e8e8; } .small { font-size: 7pt; } .caption { margin-top: 8px; }"
      ".mono { font-family: 'DejaVu Sans Mono'; }"
      "</style></head><body>";
  out += "<h1>" + SessionReport::tr("drillcal session report") + "</h1>";
  out += "<table class=\"grid\" width=\"100%\" cellspacing=\"0\" cellpadding=\"3\">";
  auto row = [&](const QString& k, const QString& v) {
    out += QString("<tr><th align=\"left\" width=\"22%\">%1</th><td>%2</td></tr>").arg(k, v);
  };
  row(SessionReport::tr("cell"), H(c.cell));
  row(SessionReport::tr("workpiece"), H(c.workpiece));
  row(SessionReport::tr("operator"), H(c.operator_name));
  row(SessionReport::tr("software version"),
      SessionReport::tr("%1 (session)  ·  report by drillcal %2")
          .arg(H(c.software_version), H(kVersion)));
  row(SessionReport::tr("session"),
      SessionReport::tr("%1  ·  created %2").arg(H(c.uuid), H(c.created_utc)));
  row(SessionReport::tr("status"), T(c.status));
  row(SessionReport::tr("file"), H(c.session_path));
  row(SessionReport::tr("SHA-256 of the file"), "<span class=\"mono\">" + H(sha256) + "</span>");
  if (!c.notes.empty()) row(SessionReport::tr("notes"), H(c.notes));
  out += "</table>";

  out += "<h2>" + SessionReport::tr("Calibration in use") + "</h2>";
  if (c.calibration_source.empty()) {
    out +=
        "<p>" +
        SessionReport::tr("This session stores no head calibration (no base detection was run).") +
        "</p>";
  } else {
    out +=
        "<p>" +
        SessionReport::tr("from %1, dated %2").arg(T(c.calibration_source), H(c.calibration_date)) +
        "</p>";
    out += QuantitiesHtml(c.calibration);
  }
  out += "<h2>" + SessionReport::tr("Steps") + "</h2>";
  {
    Table t = c.steps;
    t.caption.clear();
    QString steps = TableHtml(t, false);
    // The verdict column in colour.
    for (const char* v : {"green", "amber", "red"}) {
      steps.replace(QString("<td>%1</td>").arg(T(v)), "<td>" + VerdictHtml(v) + "</td>");
    }
    out += steps;
  }
  for (const auto& s : c.sections) out += SectionHtml(l, s);
  out += SectionHtml(l, c.export_section);
  out += "<h2>" + SessionReport::tr("Audit log") + "</h2><p>" +
         SessionReport::tr("%1 entries, %2 override(s) or acceptance(s).")
             .arg(c.audit.rows.size())
             .arg(c.overrides) +
         "</p>";
  Table audit = c.audit;
  audit.caption.clear();
  out += TableHtml(audit);
  out += "<p class=\"small\">" +
         SessionReport::tr("End of the report of session %1.").arg(H(c.uuid)) + "</p>";
  return out + "</body></html>";
}

Error FileError(const std::string& path, const QString& why) {
  return MakeError(ErrorCode::kIo, "'" + path + "' cannot be written: " + why.toStdString());
}

}  // namespace

Result<std::string> FileSha256(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) {
    return MakeError(ErrorCode::kIo,
                     "'" + path + "' cannot be read: " + f.errorString().toStdString());
  }
  QCryptographicHash h(QCryptographicHash::Sha256);
  if (!h.addData(&f)) {
    return MakeError(ErrorCode::kIo,
                     "'" + path + "' cannot be read: " + f.errorString().toStdString());
  }
  return h.result().toHex().toStdString();
}

Result<ReportFile> WriteSessionReport(const std::string& session_path,
                                      const std::string& pdf_path) {
  if (!QGuiApplication::instance()) {
    return MakeError(ErrorCode::kInternal, "the report needs a QGuiApplication (fonts)");
  }
  if (pdf_path.empty()) return MakeError(ErrorCode::kInvalidArgument, "no report file given");
  if (QFileInfo(QString::fromStdString(pdf_path)).absoluteFilePath() ==
      QFileInfo(QString::fromStdString(session_path)).absoluteFilePath()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "'" + pdf_path + "' is the session file itself; choose another report file");
  }
  auto contents = session::SessionReader::ReadAll(session_path);
  if (!contents) return contents.error();
  auto content = BuildReportContent(*contents);
  if (!content) return content.error();
  auto sha = FileSha256(session_path);
  if (!sha) return sha.error();
  auto reader = session::SessionReader::Open(session_path);

  QSaveFile file(QString::fromStdString(pdf_path));
  if (!file.open(QIODevice::WriteOnly)) return FileError(pdf_path, file.errorString());
  QPdfWriter pdf(&file);
  pdf.setResolution(300);
  pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                QMarginsF(15, 14, 15, 12), QPageLayout::Millimeter));
  pdf.setTitle(QString::fromStdString("drillcal session report " + content->uuid));
  pdf.setCreator(QString("drillcal ") + kVersion);

  QTextDocument doc;
  doc.documentLayout()->setPaintDevice(&pdf);
  QFont font("DejaVu Sans");
  font.setPointSizeF(8.5);
  // Any letter spacing turns the ligatures off, so the PDF's text reads "fi", not U+FB01.
  font.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
  doc.setDefaultFont(font);
  const double width = pdf.width();
  const double footer = pdf.resolution() * 0.25;  // a quarter inch for the page number
  const double body = pdf.height() - footer;
  doc.setPageSize(QSizeF(width, body));
  // Figure sizes in the HTML are CSS pixels (1/96 inch), which the layout scales to the PDF's
  // resolution: two figures side by side.
  const double css_px = 96.0 / pdf.resolution();
  Layout layout{doc, reader ? reader->get() : nullptr,
                static_cast<int>(std::floor((width / 2 - pdf.resolution() * 0.12) * css_px))};
  doc.setHtml(ReportHtml(layout, *content, *sha));

  const int pages = doc.pageCount();
  QPainter p;
  if (!p.begin(&pdf)) return FileError(pdf_path, "the PDF writer could not start");
  QFont foot = font;
  foot.setPointSizeF(7);
  for (int i = 0; i < pages; ++i) {
    if (i > 0 && !pdf.newPage()) {
      p.end();
      file.cancelWriting();
      return FileError(pdf_path, "the PDF writer could not start a new page");
    }
    p.save();
    p.translate(0, -i * body);
    doc.drawContents(&p, QRectF(0, i * body, width, body));
    p.restore();
    p.setFont(foot);
    p.setPen(QColor(90, 90, 90));
    const QRectF line(0, body + footer * 0.2, width, footer * 0.8);
    p.drawLine(QPointF(0, body + footer * 0.1), QPointF(width, body + footer * 0.1));
    p.drawText(
        line, Qt::AlignLeft | Qt::AlignVCenter,
        SessionReport::tr("drillcal session report · %1 · %2")
            .arg(QString::fromStdString(content->cell), QString::fromStdString(content->uuid)));
    p.drawText(line, Qt::AlignRight | Qt::AlignVCenter,
               SessionReport::tr("Page %1 of %2").arg(i + 1).arg(pages));
  }
  if (!p.end()) {
    file.cancelWriting();
    return FileError(pdf_path, "the PDF writer failed");
  }
  if (!file.commit()) return FileError(pdf_path, file.errorString());
  return ReportFile{pdf_path, *sha, pages};
}

}  // namespace drillcal::report
