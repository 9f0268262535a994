#pragma once

// What the operator entered to start a new session (the start page's form; the wizard's controller
// and worker take it). A plain value, so the workflow headers need no widget header.
#include <QMetaType>
#include <QString>

namespace drillcal::ui {

struct NewSessionRequest {
  QString cell;
  QString workpiece;
  QString operator_name;
};

}  // namespace drillcal::ui

Q_DECLARE_METATYPE(drillcal::ui::NewSessionRequest)
