#pragma once

// Export of the compensation frame to robot programs and files (see docs/SESSIONS.md, "Export").
// The correction C = actual_from_nominal (p_actual = C * p_nominal, robot base coordinates) and,
// when the programmed base BASE_nominal is given, the corrected base C * BASE_nominal. The frame
// the robot receives (BASE_DATA, wobjdata uframe, PR/UFRAME) is the corrected base when
// BASE_nominal is given, else C itself (a program written directly in robot base coordinates).
// Every format has a parser that reads back what the writer wrote to better than 1e-6 mm / 1e-6
// deg.

#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <optional>
#include <string>

namespace drillcal::robot_export {

// Output formats.
enum class ExportFormat { kKuka, kAbb, kFanuc, kJson, kCsv };

// "kuka", "abb", "fanuc", "json", "csv", and back.
const char* ExportFormatName(ExportFormat f);
std::optional<ExportFormat> ParseExportFormat(const std::string& name);

// What to export.
struct ExportRequest {
  Rigid3 actual_from_nominal = Rigid3::Identity();  // the correction C, robot base coordinates (mm)
  std::optional<Rigid3>
      nominal_base;  // BASE_nominal (robot base from programmed base); set: export C * BASE_nominal
  int base_index = 1;   // KUKA BASE_DATA[n] (1..32), Fanuc UFRAME[k] (1..9)
  int pr_index = 0;     // Fanuc PR[n] (1..999); 0: same as base_index
  std::string name;     // KUKA BASE_NAME (<= 24), ABB wobjdata identifier, Fanuc PR comment
                        // (<= 16); empty: "drillcal_base<n>"
  std::string comment;  // one line of free text for a comment (session, result id)

  // The frame the robot receives: C * BASE_nominal, or C.
  Rigid3 ExportedFrame() const;
  // Name with the default applied.
  std::string EffectiveName() const;
  // Index of the Fanuc position register.
  int EffectivePrIndex() const { return pr_index > 0 ? pr_index : base_index; }
  // Checks frames (finite, |t| <= 1e6 mm), indices and name for `format`.
  Status Validate(ExportFormat format) const;
};

// One line, written into every export, saying plainly which frame the robot receives: the corrected
// base ("corrected base = C * BASE_nominal ...") when BASE_nominal is given, else the correction
// ("correction C = actual_from_nominal (not a base: ...)").
std::string ExportedFrameMeaning(const ExportRequest& request);

// What a parser read back.
struct ParsedExport {
  ExportFormat format = ExportFormat::kJson;
  int base_index = 0;  // KUKA base / Fanuc UFRAME (0 for ABB)
  int pr_index = 0;    // Fanuc only
  std::string name;
  Rigid3 frame = Rigid3::Identity();  // the frame the robot receives
  XyzAbc frame_values;                // its numbers as written (ABB: derived from the quaternion)
  std::optional<Rigid3> actual_from_nominal;  // the correction, when the text carries it
  std::optional<Rigid3> nominal_base;         // BASE_nominal, when the text carries it
};

// Export text in `format`; errors for an invalid request.
Result<std::string> WriteExport(ExportFormat format, const ExportRequest& request);

// Reads an export text of `format` back; kParse with the line number for malformed text.
Result<ParsedExport> ParseExport(ExportFormat format, const std::string& text);

// Decimals written: translations (mm) and KUKA/Fanuc angles (deg) 7, ABB quaternion components
// 10 (see docs/SESSIONS.md for why); JSON and CSV use the shortest exact form.
inline constexpr int kLinearDecimals = 7;
inline constexpr int kAngleDecimals = 7;
inline constexpr int kQuaternionDecimals = 10;

// Fixed-point text of a value with `decimals` decimals, never "-0.000".
std::string FormatFixed(double value, int decimals);

// Parses a whole string as a finite number (C locale); nullopt otherwise.
std::optional<double> ParseNumber(const std::string& text);

}  // namespace drillcal::robot_export
