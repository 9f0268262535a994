#include "core/workflow/json_positions.h"

#include <cmath>
#include <cstdlib>

namespace drillcal::workflow {

std::string JsonChildPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string JsonElementPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

JsonPosition JsonPositionOfOffset(std::string_view text, std::size_t offset) {
  if (offset > text.size()) offset = text.size();
  JsonPosition p{1, 1};
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

// A recursive-descent scanner; recursion is bounded by the nesting limit.
class JsonScanner {
 public:
  JsonScanner(std::string_view text, int max_depth, JsonPositionIndex* index)
      : s_(text), max_depth_(max_depth), index_(index) {}

  std::optional<JsonSyntaxError> Run() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") {
      i_ = 3;
      line_start_ = 3;
    }
    SkipSpace();
    if (AtEnd()) return Fail("the text is empty; expected a JSON value");
    if (!Value("", 0)) return error_;
    SkipSpace();
    if (!AtEnd()) return Fail("unexpected text after the end of the JSON value");
    return std::nullopt;
  }

 private:
  bool AtEnd() const { return i_ >= s_.size(); }
  char Peek() const { return AtEnd() ? '\0' : s_[i_]; }
  JsonPosition Here() const { return {line_, static_cast<int>(i_ - line_start_) + 1}; }
  std::optional<JsonSyntaxError> Fail(const std::string& m) {
    if (!error_) error_ = JsonSyntaxError{Here(), m};
    return error_;
  }
  bool Error(const std::string& m) {
    Fail(m);
    return false;
  }
  std::string Found() const {
    if (AtEnd()) return "the end of the text";
    const unsigned char c = static_cast<unsigned char>(s_[i_]);
    if (c < 0x20 || c >= 0x7f) return "byte 0x" + Hex(c);
    return std::string("'") + static_cast<char>(c) + "'";
  }
  static std::string Hex(unsigned c) {
    const char* d = "0123456789abcdef";
    return {d[(c >> 4) & 15], d[c & 15]};
  }

  void SkipSpace() {
    while (!AtEnd()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++i_;
        ++line_;
        line_start_ = i_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
      } else {
        break;
      }
    }
  }

  bool Value(const std::string& path, int depth) {
    index_->at_[path] = Here();
    switch (Peek()) {
      case '{':
        return Object(path, depth + 1);
      case '[':
        return Array(path, depth + 1);
      case '"': {
        std::string ignored;
        return String(&ignored);
      }
      case 't':
        return Literal("true");
      case 'f':
        return Literal("false");
      case 'n':
        return Literal("null");
      default:
        if (Peek() == '-' || (Peek() >= '0' && Peek() <= '9')) return Number();
        if (Peek() == 'N' || Peek() == 'I')
          return Error("found " + Found() + ": NaN and Infinity are not JSON numbers");
        return Error(
            "expected a value (object, array, string, number, true, false or null), found " +
            Found());
    }
  }

  bool Literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word)
      return Error("expected '" + std::string(word) + "', found " + Found());
    i_ += word.size();
    return true;
  }

  bool Digits() {
    if (!(Peek() >= '0' && Peek() <= '9')) return Error("expected a digit, found " + Found());
    while (Peek() >= '0' && Peek() <= '9') ++i_;
    return true;
  }

  bool Number() {
    const std::size_t start = i_;
    const JsonPosition at = Here();
    if (Peek() == '-') ++i_;
    if (Peek() == '0') {
      ++i_;
      if (Peek() >= '0' && Peek() <= '9')
        return Error("a number must not start with 0 (found " + Found() + ")");
    } else if (!Digits()) {
      return false;
    }
    if (Peek() == '.') {
      ++i_;
      if (!Digits()) return false;
    }
    if (Peek() == 'e' || Peek() == 'E') {
      ++i_;
      if (Peek() == '+' || Peek() == '-') ++i_;
      if (!Digits()) return false;
    }
    const std::string token(s_.substr(start, i_ - start));
    const double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v)) {
      error_ = JsonSyntaxError{at, "the number " + token.substr(0, 40) + " is too large"};
      return false;
    }
    return true;
  }

  static void AppendUtf8(unsigned cp, std::string* out) {
    if (cp < 0x80) {
      out->push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out->push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out->push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out->push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  bool Hex4(unsigned* cp) {
    *cp = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = Peek();
      unsigned d;
      if (c >= '0' && c <= '9') {
        d = c - '0';
      } else if (c >= 'a' && c <= 'f') {
        d = c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        d = c - 'A' + 10;
      } else {
        return Error("expected 4 hex digits after \\u, found " + Found());
      }
      *cp = *cp * 16 + d;
      ++i_;
    }
    return true;
  }

  // A string; its decoded text (escapes resolved, as nlohmann reads it) goes to `out`.
  bool String(std::string* out) {
    ++i_;  // opening quote
    while (true) {
      if (AtEnd()) return Error("the text ends inside a string (a closing \" is missing)");
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return true;
      }
      if (c < 0x20)
        return Error("a control character (byte 0x" + Hex(c) +
                     ") inside a string; a string must end on its line (write \\n for a newline)");
      if (c != '\\') {
        out->push_back(static_cast<char>(c));
        ++i_;
        continue;
      }
      ++i_;
      const char e = Peek();
      ++i_;
      switch (e) {
        case '"':
          out->push_back('"');
          break;
        case '\\':
          out->push_back('\\');
          break;
        case '/':
          out->push_back('/');
          break;
        case 'b':
          out->push_back('\b');
          break;
        case 'f':
          out->push_back('\f');
          break;
        case 'n':
          out->push_back('\n');
          break;
        case 'r':
          out->push_back('\r');
          break;
        case 't':
          out->push_back('\t');
          break;
        case 'u': {
          unsigned cp;
          if (!Hex4(&cp)) return false;
          if (cp >= 0xD800 && cp <= 0xDBFF && s_.substr(i_, 2) == "\\u") {
            i_ += 2;
            unsigned lo;
            if (!Hex4(&lo)) return false;
            if (lo < 0xDC00 || lo > 0xDFFF) return Error("a \\u surrogate pair is incomplete");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xD800 && cp <= 0xDFFF) {
            return Error("a \\u surrogate pair is incomplete");
          }
          AppendUtf8(cp, out);
          break;
        }
        default:
          --i_;
          return Error("unknown escape \\" + Found() + " in a string");
      }
    }
  }

  bool Object(const std::string& path, int depth) {
    if (depth > max_depth_)
      return Error("nested deeper than " + std::to_string(max_depth_) + " levels");
    ++i_;  // {
    SkipSpace();
    if (Peek() == '}') {
      ++i_;
      return true;
    }
    std::unordered_map<std::string, JsonPosition> seen;
    while (true) {
      if (Peek() != '"') return Error("expected a key in double quotes, found " + Found());
      std::string key;
      if (!String(&key)) return false;
      SkipSpace();
      if (Peek() != ':') return Error("expected ':' after a key, found " + Found());
      ++i_;
      SkipSpace();
      const std::string child = JsonChildPath(path, key);
      const JsonPosition at = Here();
      if (auto it = seen.find(key); it != seen.end()) {
        index_->duplicates_.push_back({child, it->second, at});
      } else {
        seen.emplace(key, at);
      }
      if (!Value(child, depth)) return false;
      const int end_line = line_;
      SkipSpace();
      if (Peek() == ',') {
        ++i_;
        SkipSpace();
        if (Peek() == '}') return Error("a ',' before '}' (remove the trailing comma)");
        continue;
      }
      if (Peek() == '}') {
        ++i_;
        return true;
      }
      return Error("expected ',' or '}' after the value of '" + key.substr(0, 64) +
                   "' (is a comma missing at the end of line " + std::to_string(end_line) +
                   "?), found " + Found());
    }
  }

  bool Array(const std::string& path, int depth) {
    if (depth > max_depth_)
      return Error("nested deeper than " + std::to_string(max_depth_) + " levels");
    ++i_;  // [
    SkipSpace();
    if (Peek() == ']') {
      ++i_;
      return true;
    }
    for (std::size_t n = 0;; ++n) {
      if (!Value(JsonElementPath(path, n), depth)) return false;
      const int end_line = line_;
      SkipSpace();
      if (Peek() == ',') {
        ++i_;
        SkipSpace();
        if (Peek() == ']') return Error("a ',' before ']' (remove the trailing comma)");
        continue;
      }
      if (Peek() == ']') {
        ++i_;
        return true;
      }
      return Error(
          "expected ',' or ']' after a list element (is a comma missing at the end of "
          "line " +
          std::to_string(end_line) + "?), found " + Found());
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
  int max_depth_;
  JsonPositionIndex* index_;
  std::optional<JsonSyntaxError> error_;
};

std::optional<JsonSyntaxError> JsonPositionIndex::Scan(std::string_view text, int max_depth) {
  at_.clear();
  duplicates_.clear();
  return JsonScanner(text, max_depth, this).Run();
}

std::optional<JsonPosition> JsonPositionIndex::Find(const std::string& path) const {
  std::string p = path;
  while (true) {
    if (auto it = at_.find(p); it != at_.end()) return it->second;
    if (p.empty()) return std::nullopt;
    // The enclosing value: drop the last ".key" or "[n]".
    const auto cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
}

}  // namespace drillcal::workflow
