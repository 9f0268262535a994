#include "core/io/csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace drillcal {
namespace {
std::string Trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}
std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

int CsvTable::Column(const std::string& name) const {
  const std::string want = Lower(Trim(name));
  for (size_t i = 0; i < header.size(); ++i) {
    if (Lower(header[i]) == want) return static_cast<int>(i);
  }
  return -1;
}

Result<CsvTable> ParseCsv(const std::string& text_in, const std::string& source) {
  std::string text = text_in;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.erase(0, 3);
  }
  if (text.find('\0') != std::string::npos) {
    return MakeError(ErrorCode::kParse, source + ": is a binary file, not CSV text");
  }
  CsvTable table;
  std::vector<std::string> fields;
  std::string field;
  bool in_quotes = false, field_quoted = false;
  int line = 1, row_line = 1;
  auto end_field = [&]() {
    fields.push_back(field_quoted ? field : Trim(field));
    field.clear();
    field_quoted = false;
  };
  auto end_row = [&]() -> Status {
    end_field();
    const bool blank = fields.size() == 1 && fields[0].empty();
    const bool comment = !fields.empty() && !fields[0].empty() && fields[0][0] == '#';
    if (!blank && !comment) {
      if (table.header.empty()) {
        table.header = fields;
      } else {
        table.rows.push_back({row_line, fields});
      }
    }
    fields.clear();
    return Ok{};
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!Trim(field).empty()) {
        return MakeError(ErrorCode::kParse, source + ": line " + std::to_string(line) +
                                                ": a quote in the middle of a field");
      }
      field.clear();
      in_quotes = true;
      field_quoted = true;
    } else if (c == ',') {
      end_field();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      continue;
    } else if (c == '\n' || c == '\r') {
      (void)end_row();
      ++line;
      row_line = line;
    } else {
      field += c;
    }
  }
  if (in_quotes)
    return MakeError(ErrorCode::kParse,
                     source + ": line " + std::to_string(row_line) + ": unterminated quoted field");
  if (!field.empty() || !fields.empty()) (void)end_row();
  if (table.header.empty())
    return MakeError(ErrorCode::kParse, source + ": the file is empty (no header row)");
  return table;
}

Result<CsvTable> ReadCsvFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return MakeError(ErrorCode::kIo,
                     path + ": cannot open the file (does it exist and is it readable?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return MakeError(ErrorCode::kIo, path + ": read error");
  return ParseCsv(ss.str(), path);
}

std::optional<double> ParseFiniteDouble(const std::string& text) {
  const std::string t = Trim(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  // strtod accepts hex floats and "nan"/"inf"; only plain decimals are allowed in our files.
  for (char c : t) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e' || c == 'E'))
      return std::nullopt;
  }
  return v;
}

}  // namespace drillcal
