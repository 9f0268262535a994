#include "devices/common/line_reader.h"

#include <cctype>

namespace drillcal::devices {

std::optional<LineSpan> NextLine(std::string_view buffer, size_t from, bool cr_alone_ends_line) {
  for (size_t i = from; i < buffer.size(); ++i) {
    const char c = buffer[i];
    if (c == '\n') {
      size_t stop = i;
      if (stop > from && buffer[stop - 1] == '\r') --stop;
      return LineSpan{buffer.substr(from, stop - from), i + 1};
    }
    if (c == '\r' && cr_alone_ends_line) {
      // CR LF counts as one terminator; a CR at the very end may still be followed by LF.
      if (i + 1 < buffer.size()) {
        return LineSpan{buffer.substr(from, i - from), buffer[i + 1] == '\n' ? i + 2 : i + 1};
      }
      return LineSpan{buffer.substr(from, i - from), i + 1};
    }
  }
  return std::nullopt;
}

bool StartsWithNoCase(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[i])) !=
        std::tolower(static_cast<unsigned char>(prefix[i]))) {
      return false;
    }
  }
  return true;
}

std::string_view Trimmed(std::string_view text) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string> SplitTrimmedFields(std::string_view line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.emplace_back(Trimmed(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace drillcal::devices
