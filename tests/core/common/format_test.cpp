#include "core/common/format.h"

#include <catch2/catch.hpp>

using drillcal::Format;

TEST_CASE("Format shows no negative zeros, and keeps real signs and hyphens") {
  CHECK(Format("moves match to %.2f%%", -0.0001) == "moves match to 0.00%");
  CHECK(Format("%.3f / %.3f", -0.0004, -0.0006) == "0.000 / -0.001");
  CHECK(Format("%d", 0) == "0");
  CHECK(Format("x %.1f", -0.0) == "x 0.0");
  CHECK(Format("P1-%d", 0) == "P1-0");          // a hyphen after a name stays
  CHECK(Format("%.2e", -1e-9) == "-1.00e-09");  // an exponent makes it a real number
  CHECK(Format("%.4f", -12.5) == "-12.5000");
}
