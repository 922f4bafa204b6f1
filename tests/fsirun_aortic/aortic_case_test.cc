// The aortic case without the fluid solver: face conditions from the vessel's rings, the
// static damping weights of fsi-spec.md §2.5 (1) and (3), the circulation stepping and its
// checkpoint, run_info.yaml.
#include "fsirun/aortic/aortic_case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/params.h"
#include "common/structure_io.h"
#include "common/units.h"

namespace hv::fsi::aortic {
namespace {

namespace fs = std::filesystem;
using units::kPi;
constexpr double kMmHg = units::kDynPerCm2PerMmHg;

TriangleMesh pipe(double R, double cx, double cy, double z0, double z1, int n_t, int n_z) {
  TriangleMesh m;
  for (int i = 0; i <= n_z; ++i)
    for (int j = 0; j < n_t; ++j) {
      const double th = 2 * kPi * j / n_t;
      m.vertices.emplace_back(cx + R * std::cos(th), cy + R * std::sin(th),
                              z0 + (z1 - z0) * i / n_z);
    }
  auto v = [n_t](int i, int j) { return i * n_t + (j % n_t); };
  for (int i = 0; i < n_z; ++i)
    for (int j = 0; j < n_t; ++j) {
      m.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j)});
      m.triangles.push_back({v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)});
    }
  return m;
}

struct AorticCaseTest : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("hv_aortic_case" + std::to_string(::getpid()));
  MacGrid g;
  AorticCaseConfig cfg;
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    g.n = {32, 32, 64};
    g.lo = {0, 0, 0};
    g.h = 0.05;
    const auto m = pipe(0.6, 0.8, 0.8, 0.0, 3.2, 64, 64);
    write_stl((dir / "pipe.stl").string(), m);
    write_vertex_file((dir / "in.vertex").string(), {m.vertices.begin(), m.vertices.begin() + 64});
    write_vertex_file((dir / "out.vertex").string(), {m.vertices.end() - 64, m.vertices.end()});
    std::ofstream(dir / "vessel.yaml")
        << "format_version: 1\nunits: cm\nsurface: pipe.stl\ninlet_ring: in.vertex\n"
           "outlet_ring: out.vertex\n"
           "annulus_frame: {centre_cm: [0.8, 0.8, 1.0], normal: [0, 0, 1], "
           "reference: [1, 0, 0]}\n"
           "lvot_plane: {origin_cm: [0.8, 0.8, 0.5], normal: [0, 0, 1]}\n"
           "stj_plane: {origin_cm: [0.8, 0.8, 2.5], normal: [0, 0, 1]}\n";
    // the reference's outside damping (kappa0); the wall-strength default is checked below
    auto root = hv::ParamMap::load_string(
        "circulation: {}\nvessel: {manifest: " + (dir / "vessel.yaml").string() +
            ", mask: flood_fill, outside_kappa_factor: 1}\n",
        "run.yaml");
    cfg = AorticCaseConfig::from_params(root);
    root.done();
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(AorticCaseTest, FaceConditionsFromTheRings) {
  const AorticCase ac(cfg, g, 1e-3, 1.0);
  EXPECT_EQ(ac.inlet_face(), face_id(2, 0));
  EXPECT_EQ(ac.outlet_face(), face_id(2, 1));
  const auto f = ac.face_conditions();
  EXPECT_EQ(f[face_id(0, 0)].kind, FaceKind::kTraction);
  EXPECT_EQ(f[face_id(0, 0)].pressure, 0.0);
  EXPECT_EQ(f[face_id(1, 1)].kind, FaceKind::kVelocity);
  ASSERT_EQ(f[ac.inlet_face()].kind, FaceKind::kMixed);
  ASSERT_EQ(f[ac.inlet_face()].openings.size(), 1u);
  EXPECT_EQ(f[ac.inlet_face()].openings[0].polygon.size(), 64u);
  // P_LV(0) = 21.06 mmHg; P_Ao starts equal to it (P_initial_aorta_equal_to_ventricle)
  EXPECT_NEAR(f[ac.inlet_face()].openings[0].pressure / kMmHg, 21.06, 0.0051);
  EXPECT_EQ(f[ac.outlet_face()].openings[0].pressure, f[ac.inlet_face()].openings[0].pressure);
}

TEST_F(AorticCaseTest, StaticDampingWeights) {
  const double dt = 1e-3, kappa0 = 0.25 / dt;
  const AorticCase ac(cfg, g, dt, 1.0);
  const auto k = ac.damping();
  auto at = [&](int d, int i, int j, int kk) { return k[d][g.face_index(d, i, j, kk)] / kappa0; };
  // §2.5 (1): normal DOFs at distance 0, h, 2h from the -x face: 1, 0.5, 0 (h = 0.5 mm) ...
  EXPECT_NEAR(at(0, 0, 16, 32), 1.0, 1e-12);
  EXPECT_NEAR(at(0, 1, 16, 32), 0.5, 1e-12);
  // ... where the layer is 0 the outside-vessel damping takes over (x = 0.1 cm is outside)
  EXPECT_NEAR(at(0, 2, 16, 32), 1.0, 1e-12);
  // tangential DOFs at 0.5h, 1.5h: 0.854, 0.146
  EXPECT_NEAR(at(1, 0, 16, 32), 0.5 * (1 + std::cos(kPi / 4)), 1e-12);
  EXPECT_NEAR(at(1, 1, 16, 32), 0.5 * (1 + std::cos(3 * kPi / 4)), 1e-12);
  // an edge DOF sums two faces
  EXPECT_NEAR(at(2, 0, 0, 32), 2 * 0.5 * (1 + std::cos(kPi / 4)), 1e-12);
  // the lumen is free; inside the inlet opening nothing is damped statically
  EXPECT_EQ(at(2, 16, 16, 32), 0.0);
  EXPECT_EQ(at(2, 16, 16, 0), 0.0);
  EXPECT_EQ(at(0, 16, 16, 0), 0.0);
  // outside the pipe, away from the faces: kappa0
  EXPECT_NEAR(at(2, 26, 26, 32), 1.0, 1e-12);
}

TEST_F(AorticCaseTest, DampingWallDefaultIsAThousandKappa0Outside) {
  const double dt = 1e-3, kappa0 = 0.25 / dt;
  auto root = hv::ParamMap::load_string(
      "circulation: {}\nvessel: {manifest: " + (dir / "vessel.yaml").string() +
          ", mask: flood_fill}\n",
      "run.yaml");
  const auto c = AorticCaseConfig::from_params(root);
  EXPECT_EQ(c.vessel.wall, "damping");
  EXPECT_EQ(c.vessel.outside_kappa_factor, 1000.0);
  const AorticCase ac(c, g, dt, 1.0);
  const auto k = ac.damping();
  auto at = [&](int d, int i, int j, int kk) { return k[d][g.face_index(d, i, j, kk)] / kappa0; };
  EXPECT_NEAR(at(2, 26, 26, 32), 1000.0, 1e-9);  // outside, away from the faces
  EXPECT_NEAR(at(0, 1, 16, 32), 1000.0, 1e-9);   // outside within the face layer: the stronger
  EXPECT_EQ(at(2, 16, 16, 32), 0.0);             // the lumen is free
  // The openings' own DOFs are never outside-damped, also on the upper (outlet) face, which the
  // lattice mask calls outside (a 1000 kappa0 plug there cost 32 mmHg at the coarse inlet).
  EXPECT_EQ(at(2, 16, 16, 64), 0.0);
  EXPECT_EQ(at(2, 16, 16, 63), 0.0);
  EXPECT_EQ(at(2, 16, 16, 0), 0.0);
  auto kb = k;
  FaceField u;
  u.resize(g);
  ac.update_backflow_damping(u, kb);
  EXPECT_EQ(kb[2][g.face_index(2, 16, 16, 64)], 0.0);
  // with wall: targets the reference's kappa0
  auto root2 = hv::ParamMap::load_string("circulation: {}\nvessel: {manifest: " +
                                             (dir / "vessel.yaml").string() + ", wall: targets}\n",
                                         "run.yaml");
  const auto c2 = AorticCaseConfig::from_params(root2);
  EXPECT_EQ(c2.vessel.outside_kappa_factor, 1.0);
  EXPECT_EQ(c2.vessel.mask, "flood_fill");  // the reference's mask with the reference's wall
  // the damping wall's default mask is the unshrunk side-of-mesh lumen
  auto v = hv::ParamMap::load_string("manifest: " + (dir / "vessel.yaml").string() + "\n",
                                     "vessel.yaml");
  EXPECT_EQ(VesselParams::from_params(v).mask, "side_of_mesh");
}

TEST_F(AorticCaseTest, CirculationStepsAndCheckpoint) {
  const double dt = 1e-3;
  AorticCase ac(cfg, g, dt, 1.0);
  double t = 0;
  for (int n = 0; n < 300; ++n) {
    ac.begin_step(t);
    const double p_lv = ac.inlet_pressure();
    EXPECT_NEAR(p_lv / kMmHg, ac.lv().series_mmHg(t), 1e-9);  // table at t_n = n dt
    ac.after_step(t, 50.0, 60.0, 55.0);
    if (t < 0.02 - 1e-12) {
      EXPECT_EQ(ac.outlet_pressure(), p_lv);  // phase 1
    }
    t = (n + 1) * dt;
  }
  const auto row = ac.series_row();
  ASSERT_EQ(row.size(), 7u);
  EXPECT_NEAR(row[0], 0.3, 1e-12);
  EXPECT_EQ(row[4], 50.0);
  EXPECT_EQ(row[5], 60.0);
  EXPECT_NEAR(row[2], row[3] + 83.6698220729 * 60.0 / kMmHg, 1e-9);  // P_Ao = P_Wk + R_p Q
  Checkpoint c;
  ac.save(c);
  AorticCase b(cfg, g, dt, 1.0);
  b.load(c);
  for (auto* x : {&ac, &b}) {
    x->begin_step(0.3);
    x->after_step(0.3, 10.0, 20.0, 0.0);
  }
  EXPECT_EQ(ac.series_row(), b.series_row());
}

TEST_F(AorticCaseTest, BackflowDampingAgainstTheNetFlux) {
  const double dt = 1e-3, kappa0 = 0.25 / dt;
  AorticCase ac(cfg, g, dt, 1.0);
  // normal DOFs at distance 0 and h (2h = 0.1 cm has weight 0) inside each ring
  EXPECT_GT(ac.backflow_dofs(), 0u);
  auto k = ac.damping();
  FaceField u;
  u.resize(g);
  const size_t i_in0 = g.face_index(2, 16, 16, 0), i_in1 = g.face_index(2, 16, 16, 1);
  const size_t i_out0 = g.face_index(2, 16, 16, 64);
  u.c[2][i_in0] = -1.0;   // against forward flow (+z) at the inlet
  u.c[2][i_in1] = +1.0;   // with it
  u.c[2][i_out0] = -1.0;  // backflow at the outlet
  // step 0: stored fluxes are 0, nothing damped
  ac.update_backflow_damping(u, k);
  EXPECT_EQ(k[2][i_in0], 0.0);
  EXPECT_EQ(k[2][i_out0], 0.0);
  // forward flow: in through the inlet (-z face), out through the outlet (+z face)
  ac.after_step(0.0, 40.0, 40.0, 0.0);
  ac.update_backflow_damping(u, k);
  EXPECT_NEAR(k[2][i_in0], kappa0 * 1.0, 1e-9);  // distance 0: weight 1
  EXPECT_EQ(k[2][i_in1], 0.0);                   // agrees with the net flux
  EXPECT_NEAR(k[2][i_out0], kappa0 * 1.0, 1e-9);
  // net reversed at the outlet: now the -1 agrees
  ac.after_step(dt, 40.0, -5.0, 0.0);
  ac.update_backflow_damping(u, k);
  EXPECT_EQ(k[2][i_out0], 0.0);
  u.c[2][g.face_index(2, 16, 16, 63)] = 2.0;
  ac.update_backflow_damping(u, k);
  EXPECT_NEAR(k[2][g.face_index(2, 16, 16, 63)], kappa0 * 0.5, 1e-9);  // distance h: weight 0.5
}

TEST_F(AorticCaseTest, RunInfoYaml) {
  const AorticCase ac(cfg, g, 2e-5, 1.0);
  auto m = hv::ParamMap::load_string(ac.run_info_yaml(83, 2, "v"), "run_info.yaml");
  auto v = m.map("vessel");
  auto lvot = v.map("lvot_plane");
  EXPECT_EQ(lvot.numbers("origin", 3)[2], 0.5);
  auto grid = m.map("grid");
  EXPECT_EQ(grid.numbers("n", 3)[2], 64);
  EXPECT_EQ(m.number("dt_s"), 2e-5);
  EXPECT_EQ(m.integer("output_interval_steps"), 83);
  EXPECT_FALSE(m.has("valve"));  // no valve: section
}

}  // namespace
}  // namespace hv::fsi::aortic
