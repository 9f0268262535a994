#include "ui/review/review_data.h"

#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"

#include <QCoreApplication>

namespace drillcal::ui::review {

using session::Step;

Result<StoredFrame> LoadStoredFrame(const std::string& path, MethodChoice method) {
  auto reader = session::SessionReader::Open(path);
  if (!reader) return reader.error();
  auto s = (*reader)->Session();
  if (!s) return s.error();
  auto results = (*reader)->Results(Step::kBaseDetection);
  if (!results) return results.error();
  StoredFrame out;
  out.path = path;
  out.uuid = s->uuid;
  out.created_utc = s->metadata.created_utc;
  out.cell = s->metadata.cell;
  out.workpiece = s->metadata.workpiece;
  out.operator_name = s->metadata.operator_name;
  const session::ResultRecord* pick = nullptr;
  for (const auto& r : *results) {
    if (!method || r.method == BaseMethodName(*method)) pick = &r;  // results are oldest first
  }
  if (!pick) {
    return MakeError(ErrorCode::kNotFound,
                     "'" + path + "' has no " +
                         (method ? std::string(BaseMethodName(*method)) + " " : std::string()) +
                         "base-detection result");
  }
  out.result = *pick;
  auto sum = codec::FromJson<BaseDetectionSummary>(pick->summary, "base detection result");
  if (!sum) return sum.error();
  out.summary = *sum;
  auto snaps = (*reader)->Measurements(Step::kBaseDetection, session::kinds::kHeadCalibration);
  if (snaps && !snaps->empty()) {
    auto snap = codec::FromJson<session::HeadCalibrationSnapshot>(snaps->back().payload,
                                                                  "head calibration");
    if (snap) out.head = snap->calibration;
  }
  return out;
}

QDateTime ParseUtc(const std::string& iso) {
  QDateTime t = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODate);
  if (t.isValid()) t = t.toUTC();
  return t;
}

QColor VerdictBackground(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return QColor(150, 220, 150);
    case Verdict::kAmber:
      return QColor(250, 205, 100);
    case Verdict::kRed:
      return QColor(240, 140, 130);
  }
  return QColor(Qt::white);
}

QString VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return QCoreApplication::translate("ReviewData", "green");
    case Verdict::kAmber:
      return QCoreApplication::translate("ReviewData", "amber");
    case Verdict::kRed:
      return QCoreApplication::translate("ReviewData", "red");
  }
  return QString::fromLatin1(VerdictName(v));
}

QString StepTitle(Step step) {
  switch (step) {
    case Step::kPositionCalibration:
      return QObject::tr("Position calibration");
    case Step::kDirectionCalibration:
      return QObject::tr("Direction calibration");
    case Step::kLaserCalibration:
      return QObject::tr("Laser calibration");
    case Step::kLaserZeroing:
      return QObject::tr("Laser zeroing");
    case Step::kBaseDetection:
      return QObject::tr("Base detection");
    case Step::kExport:
      return QObject::tr("Export");
  }
  return QString::fromLatin1(session::StepName(step));
}

}  // namespace drillcal::ui::review
