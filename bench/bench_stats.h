#pragma once

// What the Monte-Carlo benches share besides their scenes: the quantile of a sample and the
// command line (CLI11, as drillcal-cli).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace drillcal::bench {

// Linear-interpolated quantile q in [0, 1] of `v` (NaN when empty).
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// Parses the command line into `app`'s options: nullopt to go on; else the exit code (0 after
// --help, 2 with CLI11's message on stderr for a bad option or value).
inline std::optional<int> ParseBenchArgs(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n%s", app.get_name().c_str(), e.what(), app.help().c_str());
    return 2;
  }
  return std::nullopt;
}

}  // namespace drillcal::bench
