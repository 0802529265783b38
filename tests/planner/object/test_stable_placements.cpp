// Stable placements on a plane: facets, tipping angles, yaw turns, footprints.
#include <tandem/planner/object/stable_placements.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/mesh_fixtures.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace {

using tandem::planner::computeStablePlacements;
using tandem::planner::footprintAt;
using tandem::planner::footprintInside;
using tandem::planner::rotatedAboutVertical;
using tandem::planner::StablePlacement;
using tandem::planner::uprightError;

constexpr double kPi = std::numbers::pi;

// The contact facet lies on z = 0, the whole object above, the COM over the
// origin at its height.
void expectPlacedOnPlane(const tandem::twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                         const tandem::twin::Pose& X_PO, double com_height) {
  double z_min = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) z_min = std::min(z_min, (X_PO * v).z());
  EXPECT_NEAR(z_min, 0.0, 1e-12);
  const Eigen::Vector3d c = X_PO * com;
  EXPECT_NEAR(c.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.z(), com_height, 1e-12);
}

TEST(StablePlacements, BoxHasSixPlacementsWithTheExpectedTippingAngles) {
  const Eigen::Vector3d size(0.1, 0.2, 0.3);
  const auto box = tandem_test::boxMesh(size);
  const auto placements = computeStablePlacements(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(placements.size(), 6u);
  for (const auto& p : placements) {
    int axis = 0;
    p.contact_normal.cwiseAbs().maxCoeff(&axis);
    const double h = 0.5 * size[axis];
    const double d = 0.5 * std::min(size[(axis + 1) % 3], size[(axis + 2) % 3]);
    EXPECT_NEAR(p.stability, std::atan(d / h), 1e-12);
    EXPECT_NEAR(p.com_height, h, 1e-12);
    EXPECT_EQ(p.footprint.size(), 4u);
    expectPlacedOnPlane(box, Eigen::Vector3d::Zero(), p.X_plane_object, h);
    // The contact normal points down once placed.
    EXPECT_NEAR((p.X_plane_object.linear() * p.contact_normal).z(), -1.0, 1e-12);
  }
  for (std::size_t i = 1; i < placements.size(); ++i) {
    EXPECT_GE(placements[i - 1].stability, placements[i].stability);
  }
  // Most stable: lying on the 0.2 x 0.3 face (normal ±x): atan(0.1 / 0.05).
  EXPECT_NEAR(std::abs(placements.front().contact_normal.x()), 1.0, 1e-12);
  EXPECT_NEAR(placements.front().stability, std::atan(2.0), 1e-12);
}

TEST(StablePlacements, FootprintIsCounterClockwiseFromAboveWithTheFacetArea) {
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  for (const auto& p : computeStablePlacements(box, Eigen::Vector3d::Zero())) {
    double area = 0.0;
    for (std::size_t i = 0; i < p.footprint.size(); ++i) {
      const auto& a = p.footprint[i];
      const auto& b = p.footprint[(i + 1) % p.footprint.size()];
      area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    int axis = 0;
    p.contact_normal.cwiseAbs().maxCoeff(&axis);
    const Eigen::Vector3d s(0.1, 0.2, 0.3);
    EXPECT_NEAR(area, s[(axis + 1) % 3] * s[(axis + 2) % 3], 1e-12);
  }
}

TEST(StablePlacements, OffCentreComLosesTheFacetsItOverhangs) {
  const auto cube = tandem_test::boxMesh({0.1, 0.1, 0.1});
  // 3 mm from the ±y and ±z facets' edges: inside, but within the 5 mm margin.
  const Eigen::Vector3d com(0.047, 0.0, 0.0);
  const auto placements = computeStablePlacements(cube, com);
  ASSERT_EQ(placements.size(), 2u);
  for (const auto& p : placements) {
    EXPECT_NEAR(std::abs(p.contact_normal.x()), 1.0, 1e-12);
    expectPlacedOnPlane(cube, com, p.X_plane_object, p.com_height);
  }
  // Standing on +x the COM is low (3 mm up), on -x high (97 mm up).
  EXPECT_GT(placements[0].contact_normal.x(), 0.0);
  EXPECT_NEAR(placements[0].stability, std::atan(0.05 / 0.003), 1e-9);
  EXPECT_NEAR(placements[1].stability, std::atan(0.05 / 0.097), 1e-9);
  // Without the margin the overhung facets come back (3 mm > 0).
  tandem::planner::StablePlacementOptions no_margin;
  no_margin.com_margin = 0.0;
  EXPECT_EQ(computeStablePlacements(cube, com, no_margin).size(), 6u);
}

TEST(StablePlacements, ComExactlyOverAnEdgeIsNotStrictlyInside) {
  const auto cube = tandem_test::boxMesh({0.1, 0.1, 0.1});
  tandem::planner::StablePlacementOptions no_margin;
  no_margin.com_margin = 0.0;
  EXPECT_EQ(computeStablePlacements(cube, {0.05, 0.0, 0.0}, no_margin).size(), 1u);  // only on +x
}

TEST(StablePlacements, UprightBottleRanksFirstAndDoesNotLieOnItsSide) {
  // A 24-sided bottle: its side facets are 9 mm wide, too narrow for the
  // 5 mm COM margin, as a real bottle on its side would roll.
  const auto bottle = tandem_test::cylinderMesh(0.035, 0.2, 24);
  const Eigen::Vector3d com(0.0, 0.0, -0.03);  // liquid: a low COM
  const auto placements = computeStablePlacements(bottle, com);
  ASSERT_EQ(placements.size(), 2u);
  EXPECT_NEAR(placements[0].contact_normal.z(), -1.0, 1e-12);  // standing on its base
  EXPECT_NEAR(uprightError(placements[0], Eigen::Vector3d::UnitZ()), 0.0, 1e-12);
  const double apothem = 0.035 * std::cos(kPi / 24);
  EXPECT_NEAR(placements[0].stability, std::atan(apothem / 0.07), 1e-9);
  EXPECT_EQ(placements[0].footprint.size(), 24u);
  EXPECT_NEAR(uprightError(placements[1], Eigen::Vector3d::UnitZ()), kPi, 1e-12);
}

TEST(StablePlacements, SquatCylinderStandsFirstAndLiesLater) {
  const auto puck = tandem_test::cylinderMesh(0.05, 0.06, 24);
  const auto placements = computeStablePlacements(puck, Eigen::Vector3d::Zero());
  ASSERT_EQ(placements.size(), 26u);
  EXPECT_NEAR(std::abs(placements[0].contact_normal.z()), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(placements[1].contact_normal.z()), 1.0, 1e-12);
  EXPECT_NEAR(placements[2].contact_normal.z(), 0.0, 1e-12);
}

TEST(StablePlacements, TallThinBoxIsMoreStableLyingThanStanding) {
  const auto box = tandem_test::boxMesh({0.04, 0.06, 0.2});
  const auto placements = computeStablePlacements(box, Eigen::Vector3d::Zero());
  ASSERT_EQ(placements.size(), 6u);
  // Lying flat (±x), lying on the edge (±y), standing (±z).
  for (int i = 0; i < 6; ++i) {
    int axis = 0;
    placements[static_cast<std::size_t>(i)].contact_normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_EQ(axis, i / 2);
  }
  EXPECT_NEAR(placements[0].stability, std::atan(0.03 / 0.02), 1e-12);
  EXPECT_NEAR(placements[5].stability, std::atan(0.02 / 0.1), 1e-12);
  EXPECT_NEAR(uprightError(placements[0], Eigen::Vector3d::UnitZ()), kPi / 2, 1e-12);
}

TEST(StablePlacements, YawPutsTheObjectFrontOnPlusXWhenPossible) {
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  for (const auto& p : computeStablePlacements(box, Eigen::Vector3d::Zero())) {
    const Eigen::Vector3d front = p.X_plane_object.linear() * Eigen::Vector3d::UnitX();
    if (std::abs(p.contact_normal.x()) < 0.5) {
      EXPECT_NEAR(front.x(), 1.0, 1e-12);
    } else {
      // Front straight down or up: +y is turned onto +x instead.
      EXPECT_NEAR((p.X_plane_object.linear() * Eigen::Vector3d::UnitY()).x(), 1.0, 1e-12);
    }
  }
}

TEST(StablePlacements, RotatedAboutVerticalKeepsTheFacetOnThePlane) {
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  const auto placements = computeStablePlacements(box, Eigen::Vector3d::Zero());
  for (const auto& p : placements) {
    for (double yaw : {0.3, kPi / 2, -2.0, kPi}) {
      const auto X = rotatedAboutVertical(p, yaw);
      expectPlacedOnPlane(box, Eigen::Vector3d::Zero(), X, p.com_height);
      EXPECT_NEAR(uprightError(p, Eigen::Vector3d::UnitZ()),
                  std::acos(std::clamp((X.linear() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)), 1e-12);
      // The turned footprint is the facet's vertices on z = 0 under X.
      const auto fp = footprintAt(p, yaw, Eigen::Vector2d::Zero());
      for (const auto& v : fp) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& m : box.vertices) {
          const Eigen::Vector3d q = X * m;
          if (std::abs(q.z()) < 1e-12) best = std::min(best, (q.head<2>() - v).norm());
        }
        EXPECT_LT(best, 1e-12);
      }
    }
  }
}

TEST(StablePlacements, FootprintInsideRespectsMarginAndWinding) {
  const std::vector<Eigen::Vector2d> ccw{{0, 0}, {1, 0}, {1, 0.5}, {0, 0.5}};
  const std::vector<Eigen::Vector2d> cw(ccw.rbegin(), ccw.rend());
  const std::vector<Eigen::Vector2d> fp{{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}};
  auto moved = [&](double x, double y) {
    std::vector<Eigen::Vector2d> out;
    for (const auto& v : fp) out.push_back(v + Eigen::Vector2d(x, y));
    return out;
  };
  EXPECT_TRUE(footprintInside(moved(0.5, 0.25), ccw, 0.0));
  EXPECT_TRUE(footprintInside(moved(0.5, 0.25), cw, 0.0));
  EXPECT_TRUE(footprintInside(moved(0.5, 0.25), ccw, 0.19));
  EXPECT_FALSE(footprintInside(moved(0.5, 0.25), ccw, 0.21));  // 0.2 m from the long edges
  EXPECT_FALSE(footprintInside(moved(0.97, 0.25), ccw, 0.0));  // overhangs the right edge
  EXPECT_FALSE(footprintInside(moved(2.0, 2.0), ccw, 0.0));
  EXPECT_FALSE(footprintInside({}, ccw, 0.0));
  EXPECT_FALSE(footprintInside(fp, {{0, 0}, {1, 0}}, 0.0));
  EXPECT_FALSE(footprintInside(fp, {{-1, -1}, {0, 0}, {1, 1}}, 0.0));  // no area
}

TEST(StablePlacements, FootprintOfAPlacementFitsOnATableTop) {
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  const auto placements = computeStablePlacements(box, Eigen::Vector3d::Zero());
  const auto& lying = placements.front();  // 0.2 x 0.3 footprint
  const std::vector<Eigen::Vector2d> top{{0, 0}, {0.25, 0}, {0.25, 0.4}, {0, 0.4}};
  const Eigen::Vector2d centre(0.125, 0.2);
  const bool long_side_along_x = [&] {
    Eigen::AlignedBox2d b;
    for (const auto& v : lying.footprint) b.extend(v);
    return b.sizes().x() > b.sizes().y();
  }();
  const double fits = long_side_along_x ? kPi / 2 : 0.0;  // long side along the table's y
  EXPECT_TRUE(footprintInside(footprintAt(lying, fits, centre), top, 0.01));
  EXPECT_FALSE(footprintInside(footprintAt(lying, fits + kPi / 2, centre), top, 0.0));
}

TEST(StablePlacements, DegenerateMeshHasNoPlacementsAndBadInputThrows) {
  tandem::twin::TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_TRUE(computeStablePlacements(flat, Eigen::Vector3d::Zero()).empty());
  EXPECT_TRUE(computeStablePlacements(tandem::twin::TriangleMesh{}, Eigen::Vector3d::Zero()).empty());
  const auto box = tandem_test::boxMesh({0.1, 0.1, 0.1});
  EXPECT_THROW((void)computeStablePlacements(box, Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
  StablePlacement p;
  EXPECT_THROW((void)uprightError(p, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(StablePlacements, ComOutsideTheHullKeepsOnlyFacetsItStandsOver) {
  // A COM 1 m above the cube: only the bottom facet has it overhead.
  const auto cube = tandem_test::boxMesh({0.1, 0.1, 0.1});
  const auto placements = computeStablePlacements(cube, {0.0, 0.0, 1.0});
  ASSERT_EQ(placements.size(), 1u);
  EXPECT_NEAR(placements[0].contact_normal.z(), -1.0, 1e-12);
}

// --- known answers ----------------------------------------------------------

// A prism along z of `length` (m) over the counter-clockwise cross-section
// `xy` (m): the triangle's vertices at z = ±length/2. Only the vertices matter
// to the hull; the triangles make it a closed mesh anyway.
tandem::twin::TriangleMesh prismMesh(const std::vector<Eigen::Vector2d>& xy, double length) {
  tandem::twin::TriangleMesh m;
  const int n = static_cast<int>(xy.size());
  for (const auto& p : xy) m.vertices.emplace_back(p.x(), p.y(), -0.5 * length);
  for (const auto& p : xy) m.vertices.emplace_back(p.x(), p.y(), 0.5 * length);
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.emplace_back(0, i + 1, i);          // bottom, CCW from below
    m.triangles.emplace_back(n, n + i, n + i + 1);  // top
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.emplace_back(i, j, n + j);
    m.triangles.emplace_back(i, n + j, n + i);
  }
  return m;
}

Eigen::Vector3d centroidOf(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

TEST(StablePlacementsKnownAnswers, RegularTetrahedronHasFourPlacementsAtAtanSqrt2) {
  tandem::twin::TriangleMesh tet;
  tet.vertices = {{0.05, 0.05, 0.05}, {0.05, -0.05, -0.05}, {-0.05, 0.05, -0.05}, {-0.05, -0.05, 0.05}};
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const auto placements = computeStablePlacements(tet, Eigen::Vector3d::Zero());
  ASSERT_EQ(placements.size(), 4u);
  // Edge a: the facet's inradius is a/(2√3), the COM's height the
  // tetrahedron's inradius a/(2√6), so the tipping angle is atan(√2).
  for (const auto& p : placements) {
    EXPECT_NEAR(p.stability, std::atan(std::sqrt(2.0)), 1e-9);
    EXPECT_EQ(p.footprint.size(), 3u);
    expectPlacedOnPlane(tet, Eigen::Vector3d::Zero(), p.X_plane_object, p.com_height);
  }
}

TEST(StablePlacementsKnownAnswers, EquilateralPrismHasFivePlacements) {
  // Side a = 6 cm, length 20 cm: 2 caps + 3 sides. Inradius r = a/(2√3).
  const double a = 0.06, len = 0.2;
  const double r = a / (2.0 * std::sqrt(3.0));
  const std::vector<Eigen::Vector2d> tri{{0.0, 2.0 * r}, {-0.5 * a, -r}, {0.5 * a, -r}};
  const auto prism = prismMesh(tri, len);
  const auto placements = computeStablePlacements(prism, Eigen::Vector3d::Zero());
  ASSERT_EQ(placements.size(), 5u);
  int caps = 0, sides = 0;
  for (const auto& p : placements) {
    if (std::abs(p.contact_normal.z()) > 0.999) {
      ++caps;  // d = r, h = len/2
      EXPECT_NEAR(p.stability, std::atan(r / (0.5 * len)), 1e-9);
    } else {
      ++sides;  // d = a/2 (the nearer ends are len/2 away), h = r: atan(√3) = 60°
      EXPECT_NEAR(p.stability, kPi / 3, 1e-9);
    }
  }
  EXPECT_EQ(caps, 2);
  EXPECT_EQ(sides, 3);
  // The sides are more stable than the tall caps.
  EXPECT_NEAR(std::abs(placements.back().contact_normal.z()), 1.0, 1e-9);
}

TEST(StablePlacementsKnownAnswers, ObtusePrismLosesTheSideTheComDoesNotProjectInto) {
  // Cross-section A(0,0), B(0.2,0), C(0.17,0.04), obtuse at C: CA·CB =
  // (−0.17)(0.03) + (−0.04)(−0.04) < 0. Centroid G = (0.12333, 0.01333).
  // G's foot on each edge line, as the parameter t along the edge (inside
  // iff 0 < t < 1):
  //   AB: t = 0.617 (inside, ends 12.3 cm and 7.7 cm away)  -> kept;
  //   BC: t = ((G−B)·(C−B)) / |C−B|² = (0.0023 + 0.000533) / 0.0025 = 1.133
  //       (6.7 mm beyond C)                                  -> lost;
  //   CA: t = 0.295 (inside)                                 -> kept.
  // Caps: G is 13.3 mm from AB, its nearest edge, > the 5 mm margin -> kept.
  // So 4 placements; no normal along BC's outward normal (0.8, 0.6, 0).
  const std::vector<Eigen::Vector2d> tri{{0.0, 0.0}, {0.2, 0.0}, {0.17, 0.04}};
  const auto prism = prismMesh(tri, 0.1);
  const Eigen::Vector3d com = centroidOf(prism.vertices);
  const Eigen::Vector3d n_bc(0.8, 0.6, 0.0);
  for (double margin : {0.005, 0.0}) {  // BC is lost whatever the margin: G's foot is outside
    tandem::planner::StablePlacementOptions options;
    options.com_margin = margin;
    const auto placements = computeStablePlacements(prism, com, options);
    ASSERT_EQ(placements.size(), 4u);
    bool has_ab = false;
    for (const auto& p : placements) {
      EXPECT_LT(p.contact_normal.dot(n_bc), 0.99);
      if (p.contact_normal.y() < -0.999) has_ab = true;
      expectPlacedOnPlane(prism, com, p.X_plane_object, p.com_height);
    }
    EXPECT_TRUE(has_ab);
  }
}

TEST(StablePlacementsKnownAnswers, ComShiftedPastTheTippingThresholdLosesTheFourSides) {
  // Box 0.1 x 0.2 x 0.3, COM moved along +z. A side facet (±x, ±y) keeps the
  // COM's projection inside iff |z_com| < 0.15 − com_margin = 0.145 m; the
  // caps (±z) keep it at the centre. So at 0.14 all 6 stay, at 0.147 only
  // the two caps, +z first (COM 3 mm above it, not 297 mm).
  const auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  EXPECT_EQ(computeStablePlacements(box, {0.0, 0.0, 0.14}).size(), 6u);
  const auto shifted = computeStablePlacements(box, {0.0, 0.0, 0.147});
  ASSERT_EQ(shifted.size(), 2u);
  EXPECT_NEAR(shifted[0].contact_normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(shifted[0].com_height, 0.003, 1e-12);
  EXPECT_NEAR(shifted[1].contact_normal.z(), -1.0, 1e-12);
}

TEST(StablePlacementsKnownAnswers, TessellatedBottleStandsOnItsCapsAndRollingSidesNeedZeroMargin) {
  // 32 sides, r = 3.5 cm: each side facet is 2 r sin(π/32) = 6.9 mm wide, so
  // the COM projects 3.4 mm from its long edges, inside the facet but under
  // the 5 mm margin. The choice: side facets are not merged (they are 0.196
  // rad apart, far beyond the coplanar tolerance) and a "rolling" side pose
  // is not reported by default, as the bottle would roll off it. With
  // com_margin 0 the 32 side poses come back, ranked last by their low
  // tipping angle atan(3.4 mm / apothem) ≈ 5.6°.
  constexpr int kSides = 32;
  const double r = 0.035;
  const auto bottle = tandem_test::cylinderMesh(r, 0.2, kSides);
  const Eigen::Vector3d com(0.0, 0.0, -0.03);
  const auto placements = computeStablePlacements(bottle, com);
  ASSERT_EQ(placements.size(), 2u);
  EXPECT_NEAR(placements[0].contact_normal.z(), -1.0, 1e-12);
  EXPECT_NEAR(placements[1].contact_normal.z(), 1.0, 1e-12);
  tandem::planner::StablePlacementOptions rolling;
  rolling.com_margin = 0.0;
  const auto all = computeStablePlacements(bottle, com, rolling);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(kSides + 2));
  const double apothem = r * std::cos(kPi / kSides);
  const double half_width = r * std::sin(kPi / kSides);
  for (std::size_t i = 2; i < all.size(); ++i) {
    EXPECT_NEAR(all[i].contact_normal.z(), 0.0, 1e-9);
    EXPECT_NEAR(all[i].stability, std::atan(half_width / apothem), 1e-6);
    EXPECT_LT(all[i].stability, all[1].stability);
  }
}

// The facets of the full hull (computeConvexHull(mesh), the index the
// placements name) over which `com` projects more than `margin` inside every
// edge, found without the placement code: the answer the subset-of-faces
// path must reproduce.
std::vector<int> holdingFacets(const tandem::twin::ConvexHull& hull, const Eigen::Vector3d& com, double margin) {
  std::vector<int> out;
  for (std::size_t f = 0; f < hull.faces.size(); ++f) {
    const auto& face = hull.faces[f];
    const double h = face.offset - face.normal.dot(com);
    if (!(h > 0.0)) continue;
    const Eigen::Vector3d q = com + h * face.normal;
    bool inside = true;
    const std::size_t m = face.vertices.size();
    for (std::size_t i = 0; i < m && inside; ++i) {
      const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(face.vertices[i])];
      const Eigen::Vector3d& b = hull.vertices[static_cast<std::size_t>(face.vertices[(i + 1) % m])];
      inside = face.normal.cross(b - a).dot(q - a) > margin * (b - a).norm();
    }
    if (inside) out.push_back(static_cast<int>(f));
  }
  return out;
}

TEST(StablePlacementsKnownAnswers, FineMeshesStandOnTheFullHullsHoldingFacets) {
  // A fine convex vase (fast path), the same vase grooved (general path) and
  // a seeded point cloud, with centred and off-centre COMs and margins: the
  // placements are exactly the full hull's holding facets, with its normals.
  auto grooved = tandem_test::vaseMesh(40, 30);
  for (int r = 5; r < 30; r += 10) {
    for (int s = 0; s < 40; ++s) {
      auto& v = grooved.vertices[static_cast<std::size_t>(r * 40 + s)];
      v.head<2>() *= (v.head<2>().norm() - 0.001) / v.head<2>().norm();
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  tandem::twin::TriangleMesh cloud;
  for (int i = 0; i < 300; ++i) cloud.vertices.emplace_back(0.06 * u(rng), 0.04 * u(rng), 0.05 * u(rng));
  int placements_seen = 0;
  for (const auto& mesh : {tandem_test::vaseMesh(60, 50), grooved, cloud}) {
    const tandem::twin::ConvexHull hull = tandem::twin::computeConvexHull(mesh);
    for (const Eigen::Vector3d& com : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.004, -0.002, 0.03)}) {
      for (double margin : {0.0, 0.005}) {
        tandem::planner::StablePlacementOptions options;
        options.com_margin = margin;
        const auto placements = computeStablePlacements(mesh, com, options);
        std::vector<int> facets;
        for (const auto& p : placements) {
          facets.push_back(p.facet);
          const auto& face = hull.faces.at(static_cast<std::size_t>(p.facet));
          EXPECT_EQ(p.contact_normal, face.normal);
          EXPECT_EQ(p.com_height, face.offset - face.normal.dot(com));
          EXPECT_EQ(p.footprint.size(), face.vertices.size());
          expectPlacedOnPlane(mesh, com, p.X_plane_object, p.com_height);
        }
        std::sort(facets.begin(), facets.end());
        EXPECT_EQ(facets, holdingFacets(hull, com, margin));
        placements_seen += static_cast<int>(placements.size());
      }
    }
  }
  EXPECT_GT(placements_seen, 12);
}

TEST(StablePlacementsKnownAnswers, MugAssetHasAnUprightPlacement) {
  const auto mug = tandem::twin::loadMesh(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/objects/mug.obj");
  const auto props = tandem::twin::volumeProperties(mug);
  const auto placements = computeStablePlacements(mug, props.centroid);
  ASSERT_FALSE(placements.empty());
  const auto upright = std::find_if(placements.begin(), placements.end(), [](const StablePlacement& p) {
    return p.contact_normal.z() < -0.999;  // standing on its base
  });
  ASSERT_NE(upright, placements.end());
  EXPECT_NEAR(uprightError(*upright, Eigen::Vector3d::UnitZ()), 0.0, 0.05);
  EXPECT_GT(upright->stability, 0.0);
}

// --- bad meshes ---------------------------------------------------------------
// Placements use only the vertices' convex hull: triangles are not read. So
// a point cloud, an open mesh or one with degenerate triangles gets the
// placements of its vertices' hull (the documented fallback); an empty or
// flat one gets none.

TEST(StablePlacementsBadMeshes, PointCloudUsesTheHullOfItsVertices) {
  auto cloud = tandem_test::boxMesh({0.1, 0.2, 0.3});
  cloud.triangles.clear();
  EXPECT_EQ(computeStablePlacements(cloud, Eigen::Vector3d::Zero()).size(), 6u);
}

TEST(StablePlacementsBadMeshes, OpenMeshUsesItsHull) {
  auto open = tandem_test::boxMesh({0.1, 0.2, 0.3});
  open.triangles.resize(open.triangles.size() - 2);  // no +x wall
  EXPECT_EQ(computeStablePlacements(open, Eigen::Vector3d::Zero()).size(), 6u);
}

TEST(StablePlacementsBadMeshes, DegenerateTrianglesAreHarmless) {
  auto box = tandem_test::boxMesh({0.1, 0.2, 0.3});
  box.triangles.emplace_back(0, 0, 0);
  box.triangles.emplace_back(0, 1, 1);
  box.vertices.push_back(box.vertices[0]);  // a repeated vertex
  EXPECT_EQ(computeStablePlacements(box, Eigen::Vector3d::Zero()).size(), 6u);
}

TEST(StablePlacementsBadMeshes, EmptyAndFlatMeshesHaveNone) {
  EXPECT_TRUE(computeStablePlacements(tandem::twin::TriangleMesh{}, Eigen::Vector3d::Zero()).empty());
  auto flat = tandem_test::cylinderMesh(0.05, 0.0, 24);  // both caps at z = 0
  EXPECT_TRUE(computeStablePlacements(flat, Eigen::Vector3d::Zero()).empty());
}

}  // namespace
