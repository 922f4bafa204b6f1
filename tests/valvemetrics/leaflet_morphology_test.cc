// Leaflet morphology on a synthetic 3-layer leaflet grid with known heights (fsi-spec.md
// §5.4): straight radial fibres give G_h and E_h in closed form, a free edge on a circle gives
// F, marked dips on the ventricular layer check billow's column range (first column in,
// commissure column out). The grid is placed in the box by a rigid map first, so the local
// frame map is checked too.
#include "tools/valvemetrics/leaflet_morphology.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tools/valvemetrics/annulus_local_frame.h"

namespace hv::metrics {
namespace {

constexpr int kJ = 24, kK = 7, kLayers = 3, kLeaflets = 2, kEach = kJ / kLeaflets;
constexpr double kR = 1.25, kDr = 0.12, kDz = 0.2, kThick = 0.022;

// Local position: radius R - k dr, height k dz - layer * thickness, plus dips on layer 2.
Eigen::Vector3d local_point(int l, int j, int k) {
  double th = 2 * M_PI * (j + 1) / kJ, r = kR - k * kDr;
  Eigen::Vector3d x(r * std::cos(th), r * std::sin(th), k * kDz - l * kThick);
  if (l == kLayers - 1) {
    if (j == 0 && k == 2) x.z() -= 0.60;          // leaflet 0, first column: counted
    if (j == kEach - 1 && k == 3) x.z() -= 0.90;  // leaflet 0 commissure column: excluded
    if (j == kEach + 5 && k == 4) x.z() -= 0.90;  // leaflet 1 interior
    if (j == kJ - 1 && k == 1) x.z() -= 2.00;     // leaflet 1 commissure column: excluded
  }
  return x;
}

TEST(LeafletMorphology, KnownHeightsBillowAndFreeEdge) {
  // Place in the box: rotate and translate, then map back through the annulus frame.
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d c(3.0, -18.5, -25.0);
  AnnulusLocalFrame frame(c, R * Eigen::Vector3d::UnitZ() * 2.0, R * Eigen::Vector3d(1, 0, 0.3));
  auto X = [&](int l, int j, int k) { return frame.to_local(R * local_point(l, j, k) + c); };
  auto m = leaflet_morphology(X, kLayers, kJ, kK, kLeaflets, 2 * kR);
  ASSERT_EQ(m.size(), 2u);
  const double gh = (kK - 1) * std::hypot(kDr, kDz), eh = (kK - 1) * kDz;
  const double r_edge = kR - (kK - 1) * kDr, chord = 2 * r_edge * std::sin(M_PI / kJ);
  const double billow0 = 2 * kDz - 2 * kThick - 0.60;  // layer 2 at (j=0, k=2)
  const double billow1 = 4 * kDz - 2 * kThick - 0.90;  // layer 2 at (j=N_each+5, k=4)
  for (int c2 = 0; c2 < 2; ++c2) {
    EXPECT_NEAR(m[c2].geometric_height_cm, gh, 1e-12);
    EXPECT_NEAR(m[c2].effective_height_cm, eh, 1e-12);
    EXPECT_NEAR(m[c2].free_edge_length_cm, kEach * chord, 1e-12);
    EXPECT_NEAR(m[c2].gh_over_r, gh / kR, 1e-12);
    EXPECT_NEAR(m[c2].f_over_d, kEach * chord / (2 * kR), 1e-12);
    EXPECT_NEAR(m[c2].eh_over_gh, eh / gh, 1e-12);
  }
  EXPECT_NEAR(m[0].billow_cm, billow0, 1e-12);
  EXPECT_NEAR(m[1].billow_cm, billow1, 1e-12);
  EXPECT_NEAR(m[0].effective_height_min_cm, eh - billow0, 1e-12);
  EXPECT_NEAR(m[1].ehmin_over_gh, (eh - billow1) / gh, 1e-12);
}

TEST(LeafletMorphology, BadIndexSpace) {
  auto X = [](int, int, int) { return Eigen::Vector3d::Zero(); };
  EXPECT_THROW(leaflet_morphology(X, 3, 25, 7, 2, 2.5), std::invalid_argument);
  EXPECT_THROW(leaflet_morphology(X, 3, 24, 1, 2, 2.5), std::invalid_argument);
}

TEST(AnnulusLocalFrame, MapsTheFrameToTheOriginAndAxes) {
  Eigen::Vector3d c(1, 2, 3), n(0, 1, 1), ref(1, 0, 0);
  AnnulusLocalFrame f(c, n, ref);
  EXPECT_NEAR((f.to_local(c)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.to_local(c + n.normalized()) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.to_local(c + ref) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_THROW(AnnulusLocalFrame(c, n, n), std::invalid_argument);
}

}  // namespace
}  // namespace hv::metrics
