#include "ui/review/session_table_model.h"

#include "ui/review/review_data.h"

#include "i18n/language.h"
#include <QBrush>
#include <QFileInfo>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

namespace drillcal::ui {
namespace {

// A filled disc in the verdict's colour: stays visible when the row is selected.
QIcon VerdictIcon(Verdict v) {
  QPixmap pm(16, 16);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(60, 60, 60), 1));
  const QColor vivid = v == Verdict::kGreen   ? QColor(30, 160, 60)
                       : v == Verdict::kAmber ? QColor(235, 155, 0)
                                              : QColor(205, 40, 30);
  p.setBrush(vivid);
  p.drawEllipse(QRectF(1.5, 1.5, 13, 13));
  return QIcon(pm);
}

}  // namespace

using namespace review;  // NOLINT: the review helpers

SessionTableModel::SessionTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SessionTableModel::setListing(std::vector<session::SessionListing> listing) {
  beginResetModel();
  rows_ = std::move(listing);
  endResetModel();
}

QString SessionTableModel::StateText(const session::SessionListing& l) {
  if (!l.readable) return tr("damaged");
  // A head check is not resumed: it finished with a verdict or it did not.
  if (!l.kind.empty()) return l.verdict ? tr("complete") : tr("did not finish");
  return l.resume.complete ? tr("complete") : tr("resumable");
}

int SessionTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int SessionTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

QVariant SessionTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const auto& l = rows_[static_cast<std::size_t>(index.row())];
  if (role == kPathRole) return QString::fromStdString(l.path);
  if (role == Qt::ToolTipRole) {
    if (!l.readable) return i18n::CoreText(l.error);
    return QString::fromStdString(l.path) + QLatin1Char('\n') + i18n::CoreText(l.resume.message);
  }
  if (role == Qt::BackgroundRole) {
    if (index.column() == kVerdict && l.verdict) return QBrush(VerdictBackground(*l.verdict));
    if (index.column() == kState && !l.readable) return QBrush(VerdictBackground(Verdict::kRed));
    return {};
  }
  if (role == Qt::DecorationRole && index.column() == kVerdict && l.verdict)
    return VerdictIcon(*l.verdict);
  if (role == Qt::ForegroundRole && index.column() == kVerdict && l.verdict)
    return QBrush(Qt::black);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case kDate: {
      if (!l.readable) return QStringLiteral("-");
      const QDateTime t = ParseUtc(l.created_utc);
      return t.isValid() ? t.toString(QStringLiteral("yyyy-MM-dd HH:mm")) + QStringLiteral(" UTC")
                         : QString::fromStdString(l.created_utc);
    }
    case kCell:
      return QString::fromStdString(l.cell);
    case kWorkpiece:
      return QString::fromStdString(l.workpiece);
    case kOperator:
      return QString::fromStdString(l.operator_name);
    case kVerdict:
      if (!l.kind.empty()) {
        // A shift head check: its own verdict, named as such.
        if (!l.verdict) return tr("head check: did not finish");
        return *l.verdict == Verdict::kGreen   ? tr("head check: within")
               : *l.verdict == Verdict::kAmber ? tr("head check: not judged")
                                               : tr("head check: drift");
      }
      return l.verdict ? VerdictText(*l.verdict) : QStringLiteral("-");
    case kState:
      return StateText(l);
    case kRemark:
      if (!l.readable) {
        // The reason names the file by its full path; the File column already shows it.
        return i18n::CoreText(l.error).replace(
            QStringLiteral("'%1'").arg(QString::fromStdString(l.path)), tr("The file"));
      }
      if (!l.summary.empty()) return i18n::CoreText(l.summary);
      return l.resume.complete ? QString() : i18n::CoreText(l.resume.message);
    case kFile:
      return QFileInfo(QString::fromStdString(l.path)).fileName();
    default:
      return {};
  }
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case kDate:
      return tr("Date");
    case kCell:
      return tr("Cell");
    case kWorkpiece:
      return tr("Workpiece");
    case kOperator:
      return tr("Operator");
    case kVerdict:
      return tr("Verdict");
    case kState:
      return tr("State");
    case kRemark:
      return tr("Remark");
    case kFile:
      return tr("File");
    default:
      return {};
  }
}

}  // namespace drillcal::ui
