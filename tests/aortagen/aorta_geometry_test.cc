// Idealized aorta: a closed surface apart from the two rings, diameters at the annulus and
// the STJ, the +0.5 cm cosine widening at the inlet face, rings on box faces after the
// placement, and the STL read back through assimp.
#include "tools/aortagen/aorta_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "common/geometry.h"
#include "common/surface_mesh.h"
#include "common/units.h"

namespace hv::aortagen {
namespace {

using Eigen::Vector3d;
using hv::analyse_edges;

AortaParams coarse() {
  AortaParams p;
  p.spacing_cm = 0.1;
  return p;
}

// Distance of each vertex of row i from the centreline point of that row, min and max.
std::pair<double, double> row_radius(const Aorta& a, const AortaParams& p, int row) {
  Vector3d c, T, N;
  centreline(p, a.s_of_row[row], c, T, N);
  double lo = 1e9, hi = 0;
  for (int j = 0; j < a.n_theta; ++j) {
    const Vector3d d = a.wall.vertices[size_t(row) * a.n_theta + j] - c;
    EXPECT_NEAR(d.dot(T), 0.0, 1e-12);  // the row lies in the normal plane
    lo = std::min(lo, d.norm());
    hi = std::max(hi, d.norm());
  }
  return {lo, hi};
}

int row_at(const Aorta& a, double s) {
  for (size_t i = 0; i < a.s_of_row.size(); ++i)
    if (std::abs(a.s_of_row[i] - s) < 1e-12) return int(i);
  ADD_FAILURE() << "no row at s = " << s;
  return 0;
}

TEST(AortaGeometry, WallOpenOnlyAtTheTwoRings) {
  for (int lobes : {0, 2, 3}) {
    AortaParams p = coarse();
    p.sinus_lobes = lobes;
    const Aorta a = build_aorta(p);
    const auto e = analyse_edges(a.wall);
    EXPECT_EQ(e.nonmanifold, 0);
    EXPECT_TRUE(e.consistently_oriented);
    ASSERT_EQ(e.boundary_loops.size(), 2u);
    EXPECT_EQ(e.boundary_edges, 2 * a.n_theta);
    std::set<int> ring_ids;
    for (const auto& loop : e.boundary_loops) {
      EXPECT_EQ(int(loop.size()), a.n_theta);
      ring_ids.insert(loop.begin(), loop.end());
    }
    const int last = int(a.s_of_row.size()) - 1;
    for (int j = 0; j < a.n_theta; ++j) {
      EXPECT_TRUE(ring_ids.count(j));
      EXPECT_TRUE(ring_ids.count(last * a.n_theta + j));
    }
    // the capped lumen is closed and outward oriented: every edge shared by two triangles,
    // and the divergence-theorem volume is positive
    const auto c = analyse_edges(a.capped);
    EXPECT_EQ(c.boundary_edges, 0);
    EXPECT_EQ(c.nonmanifold, 0);
    EXPECT_TRUE(c.consistently_oriented);
    double vol = 0;
    for (const auto& t : a.capped.triangles)
      vol +=
          a.capped.vertices[t[0]].dot(a.capped.vertices[t[1]].cross(a.capped.vertices[t[2]])) / 6;
    // A straight tube of radius 1.25 over the length is a lower bound (bulges, widening add)
    EXPECT_GT(vol, 0.95 * units::kPi * 1.25 * 1.25 * a.length_cm);
    EXPECT_LT(vol, units::kPi * 1.75 * 1.75 * a.length_cm);
  }
}

TEST(AortaGeometry, DiametersAtAnnulusStjAndInletFace) {
  const AortaParams p = coarse();
  const Aorta a = build_aorta(p);
  auto [lo0, hi0] = row_radius(a, p, row_at(a, 0.0));
  EXPECT_NEAR(lo0, 1.25, 1e-12);  // annulus: D = 2.5 cm
  EXPECT_NEAR(hi0, 1.25, 1e-12);
  auto [lo1, hi1] = row_radius(a, p, row_at(a, p.stj_height_cm));
  EXPECT_NEAR(lo1, 1.25, 1e-12);  // STJ: D = 2.5 cm
  EXPECT_NEAR(hi1, 1.25, 1e-12);
  auto [lo2, hi2] = row_radius(a, p, 0);
  EXPECT_NEAR(lo2, 1.75, 1e-12);  // inlet face: +0.5 cm
  EXPECT_NEAR(hi2, 1.75, 1e-12);
  auto [lo3, hi3] = row_radius(a, p, row_at(a, -p.inlet_extender_cm + p.inlet_taper_cm));
  EXPECT_NEAR(lo3, 1.25, 1e-12);  // 1.5 cm above the face the widening has ended
  EXPECT_NEAR(hi3, 1.25, 1e-12);
  // cosine profile half-way: 0.25 cm
  EXPECT_NEAR(radius(p, -p.inlet_extender_cm + 0.75, 1.0), 1.25 + 0.25, 1e-12);
  // sinus: 3 lobes, maximum bulge mid-height between the commissures (theta = pi/3),
  // none at a commissure (theta = 0, the reference direction)
  EXPECT_NEAR(radius(p, p.stj_height_cm / 2, units::kPi / 3), 1.25 + p.sinus_bulge_cm, 1e-12);
  EXPECT_NEAR(radius(p, p.stj_height_cm / 2, 0.0), 1.25, 1e-12);
  AortaParams two = p;
  two.sinus_lobes = 2;
  EXPECT_NEAR(radius(two, p.stj_height_cm / 2, units::kPi / 2), 1.25 + p.sinus_bulge_cm, 1e-12);
  EXPECT_NEAR(radius(two, p.stj_height_cm / 2, units::kPi), 1.25, 1e-12);
}

// A root wider at the STJ than at the annulus (ascending_diameter > annulus_diameter) is a
// smooth truncated cone: D/2 at the annulus, D_asc/2 at and above the STJ, no step, widening
// monotonically along a commissure (where the sinus lobes vanish); two lobes bulge behind the
// two leaflets (theta = 90 and 270 degrees) and vanish at both commissures.
TEST(AortaGeometry, RootWidensSmoothlyToTheStj) {
  AortaParams p = coarse();
  p.ascending_diameter_cm = 3.0;
  p.stj_height_cm = 2.1;
  p.sinus_lobes = 2;
  p.sinus_bulge_cm = 0.4;
  const double H = p.stj_height_cm;
  EXPECT_NEAR(radius(p, 0.0, 0.0), 1.25, 1e-12);
  EXPECT_NEAR(radius(p, 0.0, units::kPi / 2), 1.25, 1e-12);
  EXPECT_NEAR(radius(p, H, 0.0), 1.5, 1e-12);
  EXPECT_NEAR(radius(p, H + 1.0, units::kPi / 2), 1.5, 1e-12);
  for (double th : {0.0, 0.3, units::kPi / 2, units::kPi})
    EXPECT_NEAR(radius(p, H - 1e-7, th), radius(p, H + 1e-7, th), 1e-6) << th;
  double prev = 0;
  for (int i = 0; i <= 100; ++i) {
    const double r = radius(p, H * i / 100, 0.0);
    EXPECT_GE(r, prev - 1e-15);
    prev = r;
  }
  // mid-height: the cone (x = 1/2: 1.25 + 0.25 / 2) plus the full bulge behind each leaflet
  EXPECT_NEAR(radius(p, H / 2, units::kPi / 2), 1.375 + 0.4, 1e-12);
  EXPECT_NEAR(radius(p, H / 2, 3 * units::kPi / 2), 1.375 + 0.4, 1e-12);
  EXPECT_NEAR(radius(p, H / 2, units::kPi), 1.375, 1e-12);
  const Aorta a = build_aorta(p);
  auto [lo, hi] = row_radius(a, p, row_at(a, H));
  EXPECT_NEAR(lo, 1.5, 1e-12);
  EXPECT_NEAR(hi, 1.5, 1e-12);
}

// Placed as in the coarse box: inlet on the +x face (flow -x), outlet on the +z face.
TEST(AortaGeometry, PlacementPutsRingsOnBoxFaces) {
  AortaParams p = coarse();
  p.centre = {3.0, 0.5, 2.0};
  p.axis = {-1, 0, 0};
  p.reference = {0, 0, 1};
  const Aorta a = build_aorta(p);
  for (const auto& v : a.inlet_ring) EXPECT_NEAR(v.x(), 3.0 + p.inlet_extender_cm, 1e-12);
  for (const auto& v : a.outlet_ring) EXPECT_NEAR(v.z(), a.outlet.origin.z(), 1e-12);
  EXPECT_NEAR(a.outlet.normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(a.inlet.normal.x(), -1.0, 1e-12);
  double zmax = -1e9, xmax = -1e9;
  for (const auto& v : a.wall.vertices) zmax = std::max(zmax, v.z()), xmax = std::max(xmax, v.x());
  EXPECT_NEAR(zmax, a.outlet.origin.z(), 1e-12);  // the outlet ring is the top of the vessel
  EXPECT_NEAR(xmax, 3.0 + p.inlet_extender_cm, 1e-12);
  EXPECT_NEAR(polygon_area(a.inlet_ring), units::kPi * 1.75 * 1.75, 0.01);
  EXPECT_NEAR((a.annulus.origin - p.centre).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.stj.normal.dot(Vector3d(-1, 0, 0)), 1.0, 1e-12);
}

TEST(AortaGeometry, StlReimportThroughAssimp) {
  const Aorta a = build_aorta(coarse());
  const auto dir =
      std::filesystem::temp_directory_path() / ("hv_aortagen_stl" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "aorta.stl").string();
  write_stl(path, a.capped);
  const auto m = read_surface(path);
  EXPECT_EQ(m.triangles.size(), a.capped.triangles.size());
  EXPECT_EQ(m.vertices.size(), a.capped.vertices.size());  // joined again
  const auto e = analyse_edges(m);
  EXPECT_EQ(e.boundary_edges, 0);
  EXPECT_TRUE(e.consistently_oriented);
  Vector3d lo = m.vertices[0], hi = lo, lo0 = a.capped.vertices[0], hi0 = lo0;
  for (const auto& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  for (const auto& v : a.capped.vertices) lo0 = lo0.cwiseMin(v), hi0 = hi0.cwiseMax(v);
  EXPECT_LT((lo - lo0).norm(), 1e-5);  // binary STL stores float32
  EXPECT_LT((hi - hi0).norm(), 1e-5);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hv::aortagen
