#pragma once
// The check of a refused command line shared by the CLI tests (Catch2).

#include "tests/app/run_process.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace drillcal::testing {

// `drillcal-cli args...` is bad input: exit 2, nothing on stdout, and one line on stderr that
// contains `says` (CLI11's own usage errors add its "Run with --help" hint, which is not counted).
inline void ExpectBadInput(const std::vector<std::string>& args, const std::string& says) {
  const auto r = RunProgram("drillcal-cli", args);
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find(says) != std::string::npos);
  std::string err = r.err;
  const std::string hint = "Run with --help for more information.\n";
  if (err.size() > hint.size() && err.compare(err.size() - hint.size(), hint.size(), hint) == 0) {
    err.resize(err.size() - hint.size());
  }
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

}  // namespace drillcal::testing
