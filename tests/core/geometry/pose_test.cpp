#include "core/geometry/pose.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

TEST_CASE("XYZABC pose maps child points into the parent frame") {
  // $BASE-like frame from DEVICES.md: {FRAME: X 0.0, Y 0.0, Z 244.0, A -90.0, B 0.0, C 180.0}.
  const Rigid3 base_from_tool = RigidFromXyzAbc({0, 0, 244, -90, 0, 180});
  const Eigen::Vector3d p_in_tool(10, 0, 0);
  const Eigen::Vector3d p_in_base = base_from_tool * p_in_tool;
  // Tool X after Rz(-90) points along base -Y.
  CHECK((p_in_base - Eigen::Vector3d(0, -10, 244)).norm() < 1e-12);
  // Tool Z after Rx(180) then Rz(-90) points along base -Z.
  CHECK((base_from_tool.linear() * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitZ()).norm() <
        1e-12);
}

TEST_CASE("XYZABC <-> rigid randomised round trip") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-3000, 3000), ang(-180, 180), bang(-90, 90);
  for (int i = 0; i < 5000; ++i) {
    const XyzAbc in{pos(rng), pos(rng), pos(rng), ang(rng), bang(rng), ang(rng)};
    const Rigid3 t = RigidFromXyzAbc(in);
    const XyzAbc out = XyzAbcFromRigid(t);
    CHECK(std::abs(out.x - in.x) < 1e-9);
    CHECK(std::abs(out.y - in.y) < 1e-9);
    CHECK(std::abs(out.z - in.z) < 1e-9);
    CHECK((RigidFromXyzAbc(out).matrix() - t.matrix()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("Orthonormalised repairs a rounded rotation and keeps det +1") {
  Rigid3 t = RigidFromXyzAbc({1, 2, 3, 30, 20, 10});
  t.linear() = (t.linear() * 1e6).array().round() / 1e6;  // six decimals, as in a text file
  const Rigid3 o = Orthonormalised(t);
  CHECK((o.linear() * o.linear().transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  CHECK(o.linear().determinant() == Approx(1.0));
  CHECK(CompareFrames(o, RigidFromXyzAbc({1, 2, 3, 30, 20, 10})).rotation_deg < 1e-4);
}

TEST_CASE("CompareFrames and FormatXyzAbc") {
  const Rigid3 a = RigidFromXyzAbc({0, 0, 0, 0, 0, 0});
  const Rigid3 b = RigidFromXyzAbc({3, 4, 0, 0, 0, 2});
  const FrameDifference d = CompareFrames(a, b);
  CHECK(d.translation_mm == Approx(5));
  CHECK(d.rotation_deg == Approx(2));
  CHECK(FormatXyzAbc({12, -5, -12, -0.3, -0.05, -0.01}, 2) ==
        "X 12.00 Y -5.00 Z -12.00 A -0.30 B -0.05 C -0.01");
}
