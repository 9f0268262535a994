#include "core/basedetect/base_detection.h"
#include "tests/core/basedetect/synthetic.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace drillcal;

namespace {
HoleList Three() {
  HoleList h(3);
  h[0].id = "P1";
  h[0].p_mm = {0, 0, 0};
  h[1].id = "P2";
  h[1].p_mm = {30, 0, 0};
  h[2].id = "P3";
  h[2].p_mm = {0, 0, -30};
  return h;
}
Error Fails(const HoleList& n, const HoleList& m, BaseMethod method) {
  BaseDetectionOptions o;
  o.method = method;
  auto s = DetectBase(n, m, o);
  REQUIRE_FALSE(s.ok());
  return s.error();
}
bool Says(const Error& e, const std::string& what) {
  return e.message.find(what) != std::string::npos;
}
}  // namespace

TEST_CASE("Collinear and coincident holes are refused by every method, with a reason") {
  HoleList n = Three();
  HoleList col = n;
  col[2].p_mm = {60, 0, 0};
  for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares}) {
    const Error e = Fails(col, col, m);
    CHECK(e.code == ErrorCode::kDegenerateGeometry);
    CHECK(Says(e, "collinear"));
  }
  HoleList same = n;
  same[1].p_mm = same[0].p_mm;
  CHECK(Says(Fails(same, same, BaseMethod::kDirect), "coincide"));
  // Measured collinear while nominal is fine.
  CHECK(Says(Fails(n, col, BaseMethod::kDirect), "measured holes"));
}

TEST_CASE("Too few holes") {
  HoleList two = Three();
  two.pop_back();
  CHECK(Says(Fails(two, two, BaseMethod::kDirect), "three holes"));
  CHECK(Says(Fails(two, two, BaseMethod::kLeastSquares), "at least three"));
  HoleList one = two;
  one.pop_back();
  HoleList one_n = one;
  one_n[0].normal = Eigen::Vector3d(0, 1, 0);
  CHECK(Says(Fails(one_n, one_n, BaseMethod::kTwoHole), "two holes"));
  // lsq with only 2 fit holes because the third is a check hole.
  HoleList n = Three();
  n[2].role = HoleRole::kCheck;
  CHECK(Says(Fails(n, Three(), BaseMethod::kLeastSquares), "fit holes"));
}

TEST_CASE("Two-hole method: missing normals, P2 along the normal") {
  HoleList n = Three();
  CHECK(Says(Fails(n, n, BaseMethod::kTwoHole), "nominal surface normal"));
  n[0].normal = Eigen::Vector3d(0, 1, 0);
  CHECK(Says(Fails(n, Three(), BaseMethod::kTwoHole), "measured surface normal"));
  HoleList a = n;
  a[1].p_mm = {0, 30, 0};  // P2 straight along the normal
  CHECK(Says(Fails(a, a, BaseMethod::kTwoHole), "parallel"));
  HoleList bad = n;
  bad[0].normal = Eigen::Vector3d(0, 2, 0);
  CHECK(Says(Fails(bad, bad, BaseMethod::kTwoHole), "unit vector"));
}

TEST_CASE("Non-finite values, bad weights, duplicate and unmatched ids") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  HoleList n = Three();
  for (double v : {nan, inf}) {
    HoleList m = Three();
    m[1].p_mm.y() = v;
    const Error e = Fails(n, m, BaseMethod::kLeastSquares);
    CHECK(e.code == ErrorCode::kInvalidArgument);
    CHECK(Says(e, "'P2'"));
    CHECK(Says(e, "non-finite"));
  }
  HoleList w = Three();
  w[0].weight = 0;
  CHECK(Says(Fails(w, Three(), BaseMethod::kLeastSquares), "weight"));
  w[0].weight = nan;
  CHECK(Says(Fails(w, Three(), BaseMethod::kLeastSquares), "weight"));
  HoleList dup = Three();
  dup[2].id = "P1";
  CHECK(Says(Fails(dup, Three(), BaseMethod::kLeastSquares), "duplicate"));
  HoleList other = Three();
  other[2].id = "P9";
  CHECK(Says(Fails(n, other, BaseMethod::kLeastSquares), "'P9' has no nominal"));
  HoleList fewer = Three();
  fewer.pop_back();
  CHECK(Says(Fails(n, fewer, BaseMethod::kLeastSquares), "P3 were not measured"));
  HoleList noid = Three();
  noid[1].id = "";
  CHECK(Says(Fails(noid, Three(), BaseMethod::kLeastSquares), "without id"));
}

TEST_CASE("Option validation") {
  BaseDetectionOptions o;
  o.hole_sigma_mm = -1;
  CHECK_FALSE(o.Validate().ok());
  o = {};
  o.loss = RobustLoss::kHuber;
  CHECK_FALSE(o.Validate().ok());  // robust loss without Ceres
  o.ceres_refine = true;
  CHECK(o.Validate().ok());
  o.loss_scale_mm = 0;
  CHECK_FALSE(o.Validate().ok());
  o = {};
  o.method = BaseMethod::kDirect;
  o.ceres_refine = true;
  CHECK_FALSE(o.Validate().ok());
  o = {};
  o.targets_nominal.push_back(Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0));
  CHECK_FALSE(o.Validate().ok());
  CHECK(ParseBaseMethod("two-hole") == BaseMethod::kTwoHole);
  CHECK_FALSE(ParseBaseMethod("Direct").has_value());
  CHECK(std::string(BaseMethodName(BaseMethod::kLeastSquares)) == "lsq");
}
