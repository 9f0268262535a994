#pragma once
// Line splitting for ASCII device protocols (pure): finds the next line ending in received bytes.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drillcal::devices {

// One line found in a byte buffer.
struct LineSpan {
  std::string_view text;  // the line without its terminator
  size_t end = 0;         // offset just past the terminator
};

// The next line starting at `from`, terminated by LF (a CR before it is dropped); nullopt if no LF
// has arrived yet. With `cr_alone_ends_line`, a lone CR also ends a line (RS-232C inputs).
std::optional<LineSpan> NextLine(std::string_view buffer, size_t from = 0,
                                 bool cr_alone_ends_line = false);

// True if `text` starts with `prefix`, ignoring ASCII case.
bool StartsWithNoCase(std::string_view text, std::string_view prefix);

// `text` without leading and trailing spaces, tabs, CR and LF.
std::string_view Trimmed(std::string_view text);

// The comma-separated fields of `line`, each trimmed ("a, b,,c" -> "a", "b", "", "c").
std::vector<std::string> SplitTrimmedFields(std::string_view line);

}  // namespace drillcal::devices
