#pragma once

// docs/SCENARIO.md and its ```json examples (tests only).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace drillcal::testing {

inline std::string ReadScenarioDoc() {
  std::ifstream f(std::string(DRILLCAL_SOURCE_DIR) + "/docs/SCENARIO.md", std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The contents of every ```json ... ``` block, in order.
inline std::vector<std::string> JsonBlocks(const std::string& doc) {
  std::vector<std::string> out;
  const std::string open = "```json\n", close = "\n```";
  for (auto at = doc.find(open); at != std::string::npos; at = doc.find(open, at)) {
    at += open.size();
    const auto end = doc.find(close, at);
    if (end == std::string::npos) break;
    out.push_back(doc.substr(at, end - at));
    at = end + close.size();
  }
  return out;
}

}  // namespace drillcal::testing
