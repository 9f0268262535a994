#pragma once

#include "core/session/session_library.h"

#include <QAbstractTableModel>

#include <vector>

namespace drillcal::ui {

// Table model of a session library listing (one row per file, as ListSessions returned it): date,
// cell, workpiece, operator, verdict (coloured), state (complete / resumable / damaged), remark
// file name and remark (the reason a file is damaged or where a session resumes).
class SessionTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  // Columns in display order.
  enum Column { kDate, kCell, kWorkpiece, kOperator, kVerdict, kState, kFile, kRemark, kColumns };
  // Role that returns the session file's full path (QString).
  static constexpr int kPathRole = Qt::UserRole + 1;

  // An empty model.
  explicit SessionTableModel(QObject* parent = nullptr);

  // Replaces the rows.
  void setListing(std::vector<session::SessionListing> listing);
  // The listing row `row` (0 <= row < rowCount()).
  const session::SessionListing& listing(int row) const {
    return rows_.at(static_cast<std::size_t>(row));
  }
  // The whole listing.
  const std::vector<session::SessionListing>& listings() const { return rows_; }

  // "complete", "resumable" or "damaged" for a listing row.
  static QString StateText(const session::SessionListing& l);

  // QAbstractTableModel: one row per listing, kColumns columns, display/tooltip/colour/path roles.
  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  std::vector<session::SessionListing> rows_;
};

}  // namespace drillcal::ui
