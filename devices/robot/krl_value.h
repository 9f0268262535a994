#pragma once
// KRL value strings as KUKAVARPROXY returns and accepts them (pure, no Qt):
// "{E6POS: X 284.99, Y -694.39, Z 41.25, A 131.43, B -0.019, C 179.99, S 2, T 10, E1 0.0, ...}",
// "{FRAME: X 0.0, ...}", "{X 2700.0,Y -500.0,...}" ($config.dat style), "{AXIS: A1 0.0, ...}",
// plain REAL/INT ("2.22039314E-12"), BOOL, ENUM ("#BASE") and CHAR[] ("\"name\"") values.

#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drillcal::devices {

// One "NAME value" component of a KRL structure; `text` is the value as written (may be nested).
struct KrlField {
  std::string name;  // upper case as received ("X", "E1")
  std::string text;  // "284.994965", "TRUE", "#BASE", "{...}"
};

// A parsed KRL structure value.
struct KrlStruct {
  std::string type;  // "E6POS", "FRAME", ... or empty when the literal has no type prefix
  std::vector<KrlField> fields;

  // The field with this name (case-insensitive), or nullptr.
  const KrlField* Find(std::string_view name) const;
  // The field's value as a finite number; an error names the field and the variable.
  Result<double> Number(std::string_view name) const;
};

// Parses a KRL structure literal; an empty string is an error (unknown variable).
Result<KrlStruct> ParseKrlStruct(std::string_view text);

// Formats a structure back into KRL syntax: "{TYPE: A 1.0, B 2}" ("{A 1.0, B 2}" without type).
std::string FormatKrlStruct(const KrlStruct& s);

// Parses a KRL REAL or INT ("284.994965", "-1.5E-3", "2", "+.5"); NaN, inf and text are errors.
Result<double> ParseKrlReal(std::string_view text);

// Formats a number as a KRL REAL the controller stores exactly: rounded to single precision,
// shortest digits that round-trip, always with a decimal point, exponents as "1.5E-12".
// The value must be finite and within single-precision range (DRILLCAL_CHECK otherwise).
std::string FormatKrlReal(double value);

// X, Y, Z (mm) and A, B, C (deg) of a FRAME, POS, E6POS or untyped literal; S, T, E1.. ignored.
Result<XyzAbc> ParseKrlFrame(std::string_view text);

// "{X 1.5,Y 2.0,Z 3.0,A 0.0,B 0.0,C 0.0}" (untyped, as in $config.dat) or "{FRAME: X 1.5, ...}"
// when `type` is given. Values must be finite (callers validate; see ValidateFrame).
std::string FormatKrlFrame(const XyzAbc& frame, std::string_view type = "");

// Checks that a frame is finite and within single-precision KRL range; the error names `what`.
Status ValidateFrame(const XyzAbc& frame, const std::string& what);

// Joint angles A1..A6 (deg) of an AXIS or E6AXIS literal.
Result<std::array<double, 6>> ParseKrlAxis(std::string_view text);

// True if a and b agree within single-precision tolerance (2 float epsilons of the larger
// magnitude, about 2.5 ulp, at least 2 epsilons absolute); with `angle_deg` they compare modulo
// 360.
bool SameKrlReal(double a, double b, bool angle_deg = false);

// Compares a value that was written with the value read back: numbers within single-precision
// tolerance, structures field by field for the fields that were written (A/B/C/A1..A6 modulo 360),
// BOOL/ENUM case-insensitively, everything else exactly. On mismatch the message says what differs.
Status CompareWrittenValue(std::string_view written, std::string_view read_back);

// True if `name` is a plausible KRL variable reference: ASCII letters, digits, _ $ . [ ] , and
// spaces inside brackets, 1..200 characters, starting with a letter, '$' or '_'.
bool IsValidKrlVariableName(std::string_view name);

}  // namespace drillcal::devices
