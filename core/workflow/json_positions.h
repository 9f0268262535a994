#pragma once

// Where each value of a JSON text starts (line and column), by its path, so that a reader of a
// hand-written file can name the line of a bad field. nlohmann::json does not report positions;
// this is a small validating scanner (RFC 8259) with a nesting limit, safe on any input.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace drillcal::workflow {

// A 1-based position in a text: line, and column in bytes from the start of the line.
struct JsonPosition {
  int line = 0;
  int column = 0;
};

// A syntax error of a JSON text: where, and what was expected.
struct JsonSyntaxError {
  JsonPosition at;
  std::string message;
};

// The same key twice in one object (nlohmann keeps the last one silently).
struct JsonDuplicateKey {
  std::string path;     // the path of the repeated key, e.g. "plate.name"
  JsonPosition first;   // the first occurrence's value
  JsonPosition second;  // the repeated one
};

// Paths: "" is the root, "plate" a key of the root, "datum_holes[2].p_mm[1]" an array element.
std::string JsonChildPath(const std::string& parent, std::string_view key);
std::string JsonElementPath(const std::string& parent, std::size_t index);

// The start position of every value of a JSON text, by path.
class JsonPositionIndex {
 public:
  // Scans `text` (a leading UTF-8 byte-order mark is skipped). Returns the first syntax error, or
  // nullopt when the text is one valid JSON value nested at most `max_depth` levels deep. The
  // index keeps the values scanned before an error.
  std::optional<JsonSyntaxError> Scan(std::string_view text, int max_depth = 64);

  // The position of `path`; of its nearest enclosing value when it does not exist (a missing key
  // is reported at its object); nullopt when not even the root was scanned.
  std::optional<JsonPosition> Find(const std::string& path) const;
  // True when `path` itself was scanned.
  bool Contains(const std::string& path) const { return at_.count(path) > 0; }
  // Keys that appear twice in one object, in text order.
  const std::vector<JsonDuplicateKey>& duplicates() const { return duplicates_; }

 private:
  friend class JsonScanner;
  std::unordered_map<std::string, JsonPosition> at_;
  std::vector<JsonDuplicateKey> duplicates_;
};

// The line and column of byte `offset` of `text` (clamped to its end).
JsonPosition JsonPositionOfOffset(std::string_view text, std::size_t offset);

}  // namespace drillcal::workflow
