// valvemetrics' morphology and orifice area on a valve made by the real generator
// (valvegen, N = 96, case 1.57d): the manifest's index map must address the generator's
// vertices, and the morphology must agree with valvegen's own independent checks of the same
// quantities in its summary (centre-fibre arc length = G_h, free-edge arc length = F, lowest
// leaflet point = billow), to round-off.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/manifest.h"
#include "common/structure_io.h"
#include "tools/valvemetrics/annulus_local_frame.h"
#include "tools/valvemetrics/leaflet_morphology.h"
#include "tools/valvemetrics/orifice_area.h"

namespace hv::metrics {
namespace {
namespace fs = std::filesystem;

TEST(GeneratedValve, MorphologyMatchesTheGeneratorsChecks) {
  const char* bin = std::getenv("HV_BINARY_ROOT");
  const char* src = std::getenv("HV_SOURCE_ROOT");
  ASSERT_NE(bin, nullptr);
  ASSERT_NE(src, nullptr);
  fs::path dir = fs::temp_directory_path() / "valvemetrics_generated_valve";
  fs::remove_all(dir);
  std::string cmd = std::string(bin) + "/valvegen/valvegen " + src +
                    "/params/valves/bicuspid_1.57d.yaml --N 96 -o " + dir.string() + " > " +
                    dir.string() + ".log 2>&1";
  int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << cmd;
  ValveManifest m = read_manifest((dir / "valve.yaml").string());
  auto x = read_vertex_file((dir / (m.name + ".vertex")).string());
  ASSERT_EQ(long(x.size()), m.n_vertices);
  AnnulusLocalFrame f(m.frame.centre, m.frame.normal, m.frame.reference);
  auto X = [&](int l, int j, int k) { return f.to_local(x[size_t(m.vertex(l, j, k))]); };
  auto lm = leaflet_morphology(X, m.layers, m.j_max, m.k_max, m.n_leaflets, m.annulus_diameter_cm);
  ASSERT_EQ(lm.size(), 2u);
  auto summary = [&](const std::string& k) {
    auto it = m.summary.find(k);
    if (it == m.summary.end()) ADD_FAILURE() << "valvegen summary has no " << k;
    return it == m.summary.end() ? std::nan("") : it->second;
  };
  double lowest = summary("check_lowest_leaflet_point_above_annulus_plane_cm");
  for (int c = 0; c < 2; ++c) {
    std::string s = std::to_string(c);
    EXPECT_NEAR(lm[c].geometric_height_cm,
                summary("check_geometric_height_centre_fibre_leaflet" + s + "_cm"), 1e-9);
    EXPECT_NEAR(lm[c].free_edge_length_cm,
                summary("check_free_edge_arc_length_leaflet" + s + "_cm"), 1e-9);
    EXPECT_GE(lm[c].billow_cm,
              lowest - 1e-12);  // over all leaflet points vs. one layer, no commissures
    EXPECT_NEAR(lm[c].f_over_d, lm[c].free_edge_length_cm / m.annulus_diameter_cm, 1e-15);
  }
  // Orifice of the as-generated (open, zero-pressure) valve: one rim loop, inside the
  // free-edge polygon, which lies inside the annulus disc.
  std::vector<Eigen::Vector2d> xy, edge;
  for (int l = 0; l < m.layers; ++l)
    for (int k = 0; k < m.k_max; ++k)
      for (int j = 0; j < m.j_max; ++j) xy.emplace_back(X(l, j, k).x(), X(l, j, k).y());
  for (int j = 0; j < m.j_max; ++j)
    edge.emplace_back(X(0, j, m.k_max - 1).x(), X(0, j, m.k_max - 1).y());
  OrificeArea o = orifice_area(xy);
  EXPECT_EQ(o.loops, 1u);
  EXPECT_GT(o.area_cm2, 0.5 * polygon_area_2d(edge));
  EXPECT_LT(o.area_cm2, polygon_area_2d(edge));
  EXPECT_LT(polygon_area_2d(edge), M_PI * 1.25 * 1.25);
}

}  // namespace
}  // namespace hv::metrics
