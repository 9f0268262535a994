// The independent cell's bent part (issue 15, item 6) against plain geometry: the surface's points
// lie on one circle of the radius a chord with that sagitta has, their distances along it are
// kept, sections across the part stay straight, the bend goes where its direction says.
#include "core/geometry/rotation.h"
#include "core/physcell/physical_cell.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace drillcal;
using namespace drillcal::physcell;
using Catch::Matchers::WithinAbs;

namespace {

// A cell whose workpiece frame is the robot base (no base offset, no installation error), with
// program holes along the part's x axis every 750 mm and one beside the middle one.
PhysicalCellConfig LongPart(double sag_mm, double direction_deg) {
  PhysicalCellConfig c;
  c.head.camera.fx = c.head.camera.fy = 12500;
  c.head.camera.cx = 799.5;
  c.head.camera.cy = 599.5;
  c.plate.holes = {{"P1", {0, 0}, 1.5}, {"P2", {-10, 0}, 1.5}};
  c.part.nominal_base = {0, 0, 0, 0, 0, 0};
  c.part.installation_error = {0, 0, 0, 0, 0, 0};
  c.part.datum_holes = {{"D1", {-1500, 0, 0}, {0, 0, 1}},
                        {"D2", {0, 0, 0}, {0, 0, 1}},
                        {"D3", {1500, 300, 0}, {0, 0, 1}}};
  c.part.program_holes = {{-1500, 0, 0}, {-750, 0, 0}, {0, 0, 0},
                          {750, 0, 0},   {1500, 0, 0}, {0, 300, 0}};
  c.part.bending.sag_mm = sag_mm;
  c.part.bending.length_mm = 3000;
  c.part.bending.direction_deg = direction_deg;
  return c;
}

// The centre of the circle through a, b, c (plain geometry: the point of their plane equidistant
// from all three).
Eigen::Vector3d Circumcentre(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a, w = u.cross(v);
  return a +
         (v.squaredNorm() * w.cross(u) + u.squaredNorm() * v.cross(w)) / (2.0 * w.squaredNorm());
}

}  // namespace

TEST_CASE("the bent part's surface lies on the circle its sagitta gives, lengths kept") {
  const PhysicalCell cell(LongPart(0.4, 0.0));
  const auto p = cell.TrueProgramHolesInBase();
  REQUIRE(p.size() == 6);
  // The middle stays; the ends stand the sagitta off the straight line through it, along +z.
  CHECK((p[2] - Eigen::Vector3d::Zero()).norm() < 1e-12);
  CHECK_THAT(p[0].z(), WithinAbs(0.4, 1e-6));
  CHECK_THAT(p[4].z(), WithinAbs(0.4, 1e-6));
  CHECK_THAT(p[1].z(), WithinAbs(0.1, 1e-6));  // a quarter of the sagitta at half the distance
  CHECK_THAT(p[0].y(), WithinAbs(0.0, 1e-12));
  // One circle through all five points on the part's axis, of radius L^2 / (8 s).
  const Eigen::Vector3d o = Circumcentre(p[0], p[2], p[4]);
  const double r = (p[0] - o).norm();
  CHECK_THAT(r, WithinAbs(3000.0 * 3000.0 / (8 * 0.4), 1.0));
  for (int i : {1, 3}) CHECK_THAT((p[i] - o).norm(), WithinAbs(r, 1e-4));
  // Arc lengths between neighbours are the drawing's 750 mm.
  for (int i = 0; i < 4; ++i) {
    const double angle = std::acos(((p[i] - o).normalized()).dot((p[i + 1] - o).normalized()));
    CHECK_THAT(r * angle, WithinAbs(750.0, 1e-3));
  }
  // A section across the part stays straight: the hole beside the middle one keeps its offset.
  CHECK((p[5] - Eigen::Vector3d(0, 300, 0)).norm() < 1e-9);
  // Datum holes are bent as the part is (the one at the far end also 300 mm across).
  const auto d = cell.TrueDatumHolesInBase();
  CHECK((d[0] - p[0]).norm() < 1e-9);
  CHECK_THAT(d[2].z(), WithinAbs(0.4, 1e-6));
  CHECK_THAT(d[2].y(), WithinAbs(300.0, 1e-9));
}

TEST_CASE("the part bends where its direction points, and not at all without a sagitta") {
  const auto in_plane = PhysicalCell(LongPart(-0.3, 90.0)).TrueProgramHolesInBase();
  CHECK_THAT(in_plane[0].y(), WithinAbs(-0.3, 1e-6));
  CHECK_THAT(in_plane[0].z(), WithinAbs(0.0, 1e-9));
  const auto oblique = PhysicalCell(LongPart(0.4, 30.0)).TrueProgramHolesInBase();
  CHECK_THAT(oblique[4].y(), WithinAbs(0.4 * std::sin(kPi / 6), 1e-6));
  CHECK_THAT(oblique[4].z(), WithinAbs(0.4 * std::cos(kPi / 6), 1e-6));
  const PhysicalCellConfig straight = LongPart(0.0, 0.0);
  const auto flat = PhysicalCell(straight).TrueProgramHolesInBase();
  for (size_t i = 0; i < flat.size(); ++i)
    CHECK((flat[i] - straight.part.program_holes[i]).norm() == 0.0);
}

TEST_CASE("the physical cell refuses a bending it cannot be") {
  PhysicalCellConfig c = LongPart(0.4, 0.0);
  CHECK(c.Validate().ok());
  c.part.bending.sag_mm = std::numeric_limits<double>::quiet_NaN();
  CHECK(c.Validate().error().message.find("the part's bending") != std::string::npos);
  c = LongPart(0.4, 0.0);
  c.part.bending.length_mm = 50;
  CHECK_FALSE(c.Validate().ok());
  c = LongPart(80, 0.0);
  CHECK_FALSE(c.Validate().ok());
}
