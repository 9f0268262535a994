#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/common/result.h"
#include "core/model/measurement_model.h"
#include "core/session/session_types.h"

#include <QColor>
#include <QDateTime>
#include <QString>

#include <optional>
#include <string>

namespace drillcal::ui::review {

// Which base-detection result of a session the review shows: the newest of one method, or the
// newest of any method (nullopt).
using MethodChoice = std::optional<BaseMethod>;

// One session's compensation frame as stored (decoded, nothing recomputed).
struct StoredFrame {
  std::string path;
  std::string uuid, created_utc, cell, workpiece, operator_name;
  session::ResultRecord result;         // the base-detection result the frame comes from
  BaseDetectionSummary summary;         // its decoded summary (actual_from_nominal, residuals)
  std::optional<HeadCalibration> head;  // the head calibration snapshot the detection used
};

// Reads the newest base-detection result of `method` (any method when nullopt) and the head
// calibration snapshot of a session file; a session without such a result is kNotFound.
Result<StoredFrame> LoadStoredFrame(const std::string& path, MethodChoice method);

// Session creation time (ISO 8601 UTC) as a UTC QDateTime (invalid when unparsable).
QDateTime ParseUtc(const std::string& iso);

// Colour of a verdict for backgrounds (green / amber / red, light enough for black text).
QColor VerdictBackground(Verdict v);

// "green" / "amber" / "red" for people ("GREEN" style is not used).
QString VerdictText(Verdict v);

// A step's name for people ("Position calibration").
QString StepTitle(session::Step step);

}  // namespace drillcal::ui::review
