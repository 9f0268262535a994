#include "core/paper/reproduction.h"

#include <catch2/catch.hpp>

#include <map>

using namespace drillcal::paper;

namespace {
std::map<std::string, ReproductionItem> ByItem() {
  std::map<std::string, ReproductionItem> m;
  for (const auto& it : ReproducePaper()) m[it.item] = it;
  return m;
}
}  // namespace

TEST_CASE("Number classifier: reproduced, sign typo, digit typo, not reproduced") {
  std::string why;
  CHECK(ClassifyNumber(50.11, 50.1094, 2, 0.005, &why) == ReproVerdict::kReproduced);
  CHECK(ClassifyNumber(5.0988, -5.09885, 4, 1.5e-4, &why) == ReproVerdict::kTypo);
  CHECK(why.find("sign") != std::string::npos);
  CHECK(ClassifyNumber(0.5513, 8.5513, 4, 1.5e-4, &why) == ReproVerdict::kTypo);
  CHECK(why.find("digit") != std::string::npos);
  CHECK(ClassifyNumber(-0.0543, -0.0597, 4, 1.5e-4, &why) ==
        ReproVerdict::kNotReproduced);  // two digits
  CHECK(ClassifyNumber(-186.5838, -185.135, 4, 2e-3, &why) == ReproVerdict::kNotReproduced);
  // Only the last digit differs: a numerical disagreement, not a typo.
  CHECK(ClassifyNumber(1.4468, 1.4461, 4, 1.5e-4, &why) == ReproVerdict::kNotReproduced);
  CHECK(ClassifyNumber(12.37, 12.31, 2, 0.005, &why) == ReproVerdict::kNotReproduced);
  // One digit before the last: a typo (the corrected value agrees within the tolerance).
  CHECK(ClassifyNumber(1.4768, 1.4468, 4, 1.5e-4, &why) == ReproVerdict::kTypo);
  // Two swapped neighbours, also across the decimal point.
  CHECK(ClassifyNumber(1.4486, 1.4468, 4, 1.5e-4, &why) == ReproVerdict::kTypo);
  CHECK(why.find("swapped") != std::string::npos);
  CHECK(ClassifyNumber(21.5, 12.5, 1, 0.05, &why) == ReproVerdict::kTypo);
  CHECK(ClassifyNumber(1.25, 12.5, 2, 0.005, &why) == ReproVerdict::kNotReproduced);  // a shift
  // The correction must agree within the tolerance, not within one unit of the last digit.
  CHECK(ClassifyNumber(1.4768, 1.4466, 4, 1.5e-4, &why) == ReproVerdict::kNotReproduced);
}

TEST_CASE("The paper's key findings are what the tables give") {
  const auto m = ByItem();
  CHECK(m.at("Table 1 -> pixel scale from d12, d13, d14, d15 = 10 mm (px/mm)").verdict ==
        ReproVerdict::kReproduced);
  CHECK(m.at("Table 1 -> Table 2: P2 y (mm)").verdict == ReproVerdict::kTypo);
  CHECK(m.at("Table 1 -> Table 2: P4 y (mm)").verdict == ReproVerdict::kTypo);
  CHECK(m.at("Table 1 -> Table 2: P1 x (mm)").verdict == ReproVerdict::kReproduced);
  CHECK(m.at("Table 6 -> laser beam angle theta_z = arcsin(10/10.4) (deg)").verdict ==
        ReproVerdict::kReproduced);
  const auto& eq1 =
      m.at("Equation 1 -> spindle hole (dx, dy) in visual coordinates (mm), l1 = 185, l2 = 109");
  CHECK(eq1.verdict == ReproVerdict::kNotReproduced);
  const auto& scale = m.at("Table 7 -> Table 8: pixel scale the conversion actually used (px/mm)");
  // 46.42085: computed without drillcal's code by tests/core/paper/independent_values.py.
  CHECK(scale.ours[0] == Approx(46.42085).margin(2e-4));
  const auto& lsq =
      m.at("Tables 8, 10 -> compensation frame, least squares method: X, Y, Z (mm), A, B, C (deg)");
  CHECK(lsq.verdict == ReproVerdict::kNotReproduced);
  REQUIRE(lsq.ours.size() == 6);
  for (const auto& it : ReproducePaper()) {
    CHECK_FALSE(it.reason.empty());
    CHECK((it.paper.empty() || it.paper.size() == it.ours.size() ||
           it.item.find("bound") != std::string::npos ||
           it.item.find("theta (deg)") != std::string::npos));
  }
}

TEST_CASE("Markdown lists every item with its verdict") {
  const auto items = ReproducePaper();
  const std::string md = ReproductionMarkdown(items);
  CHECK(md.find("| " + std::to_string(items.size()) + " |") != std::string::npos);
  CHECK(md.find("not_reproduced") != std::string::npos);
}
