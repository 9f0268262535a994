#pragma once
// Shared by the libFuzzer harnesses of tests/fuzz (docs/FUZZING.md): an invariant check that
// aborts with what was violated (a libFuzzer crash, a failed replay test), and small helpers.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

// An invariant of the parser under test; a violation aborts (never used for expected errors).
#define FUZZ_CHECK(cond)                                                                       \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "%s:%d: fuzz invariant violated: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)

namespace drillcal::fuzz {

inline std::string_view AsView(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// a and b are the same number to `rel` of the larger magnitude (at least `rel` absolute).
inline bool Near(double a, double b, double rel = 1e-12) {
  if (a == b) return true;
  const double scale = std::fmax(1.0, std::fmax(std::fabs(a), std::fabs(b)));
  return std::fabs(a - b) <= rel * scale;
}

}  // namespace drillcal::fuzz
