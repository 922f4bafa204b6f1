// IBMethod: the midpoint step against a stand-in fluid with a known response, the YAML
// `structures:` section and its bad-input paths.
#include "fsirun/ib/ib_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/manifest.h"
#include "common/params.h"
#include "common/structure_io.h"

namespace hv::fsi::ib {
namespace {

namespace fs = std::filesystem;

// A fluid whose every face DOF obeys rho du/dt = f - rho gamma u (implicit in time):
//   u^{n+1} = (u^n + dt f / rho) / (1 + dt gamma).
// With no coupling between DOFs, a marker's velocity is (J S F)/(rho gamma) at steady state,
// so a structure at rest is exactly one whose total nodal force vanishes.
class DampedFluid : public FluidInterface {
 public:
  DampedFluid(const MacGrid& g, double gamma) : g_(g), gamma_(gamma) {
    u_.resize(g);
    prev_.resize(g);
  }
  const MacGrid& grid() const override { return g_; }
  const FaceField& velocity() const override { return u_; }
  const FaceField& previous_velocity() const override { return prev_; }
  void advance(const FaceField& f, double dt) override {
    prev_ = u_;
    for (int d = 0; d < 3; ++d)
      for (size_t i = 0; i < u_.c[d].size(); ++i)
        u_.c[d][i] = (u_.c[d][i] + dt * f.c[d][i]) / (1.0 + dt * gamma_);
    t_ += dt;
  }
  GhostRule ghost_rule(int, int axis, int) const override {
    return g_.periodic[axis] ? GhostRule::kPeriodic : GhostRule::kOdd;
  }
  double time() const override { return t_; }
  FaceField& u() { return u_; }

 private:
  MacGrid g_;
  double gamma_;
  FaceField u_, prev_;
  double t_ = 0.0;
};

MacGrid periodic_box(int n) {
  MacGrid g;
  g.n = {n, n, n};
  g.h = 1.0 / n;
  g.periodic = {true, true, true};
  return g;
}

hv::Structure one_point(const Vec3& x, double kappa, double eta) {
  hv::Structure s;
  s.name = "point";
  s.vertices = {x};
  s.targets = {{0, kappa, eta}};
  return s;
}

TEST(IBMethod, TetheredPointSettlesWhereTargetForceBalancesLoad) {
  const MacGrid g = periodic_box(16);
  DampedFluid fluid(g, 100.0);
  for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
    IBMethod ib(g, ghost_rules_of(fluid));
    StructureOptions opt;
    opt.name = "point";
    opt.kernel = kernel;
    const Vec3 anchor(0.43, 0.51, 0.62);
    const double kappa = 10.0;
    ib.add_structure(one_point(anchor, kappa, 0.0), opt);
    const Vec3 load(0.2, -0.1, 0.05);  // dyn
    ib.set_external_force({load});
    for (int n = 0; n < 400; ++n) ib.step(fluid, 0.01);
    const Vec3 disp = ib.positions()[0] - anchor;
    // kappa * displacement = load
    const double err = (kappa * disp - load).norm() / load.norm();
    std::printf(
        "%s tethered point: kappa*disp = (%.6f %.6f %.6f), load (%.3f %.3f %.3f), rel err %.2e\n",
        kernel_name(kernel).c_str(), kappa * disp[0], kappa * disp[1], kappa * disp[2], load[0],
        load[1], load[2], err);
    EXPECT_LT(err, 1e-8);
    EXPECT_LT(ib.velocities()[0].norm(), 1e-8);
    // elastic energy of the target spring, kappa/2 |disp|^2
    EXPECT_NEAR(ib.energy(), 0.5 * kappa * disp.squaredNorm(), 1e-15);
  }
}

TEST(IBMethod, MidpointRuleAdvectsWithAUniformFlowExactly) {
  const MacGrid g = periodic_box(12);
  DampedFluid fluid(g, 0.0);  // gamma 0, no force: u stays
  const Vec3 V(0.3, -0.2, 0.7);
  for (int d = 0; d < 3; ++d) std::fill(fluid.u().c[d].begin(), fluid.u().c[d].end(), V[d]);
  IBMethod ib(g, ghost_rules_of(fluid));
  hv::Structure s;
  s.vertices = {Vec3(0.1, 0.2, 0.3), Vec3(0.5, 0.55, 0.61), Vec3(0.97, 0.02, 0.5)};
  StructureOptions opt;
  opt.name = "free";
  ib.add_structure(s, opt);
  const auto X0 = ib.positions();
  const double dt = 0.013;
  for (int n = 0; n < 100; ++n) ib.step(fluid, dt);
  for (size_t k = 0; k < X0.size(); ++k)
    EXPECT_LT((ib.positions()[k] - (X0[k] + 100 * dt * V)).norm(), 1e-12);
}

// Two markers joined by a linear spring of stiffness 20 dyn/cm and rest length 0.15 cm.
void add_spring_pair(IBMethod& ib, const Vec3& a, const Vec3& b) {
  hv::Structure s;
  s.vertices = {a, b};
  s.springs = {{0, 1, 20.0, 0.15, 0, {}, ""}};
  StructureOptions opt;
  opt.name = "pair";
  ib.add_structure(s, opt);
}

TEST(IBMethod, SpringPairRelaxesToRestLengthAndConservesMomentum) {
  const MacGrid g = periodic_box(16);
  DampedFluid fluid(g, 50.0);
  IBMethod ib(g, ghost_rules_of(fluid));
  add_spring_pair(ib, Vec3(0.40, 0.5, 0.5), Vec3(0.65, 0.52, 0.5));
  const Vec3 c0 = 0.5 * (ib.positions()[0] + ib.positions()[1]);
  for (int n = 0; n < 1500; ++n) ib.step(fluid, 0.005);
  const double L = (ib.positions()[1] - ib.positions()[0]).norm();
  EXPECT_NEAR(L, 0.15, 1e-6);
  // Newton's third law: equal and opposite forces, equal kernels: the midpoint stays put.
  const Vec3 c1 = 0.5 * (ib.positions()[0] + ib.positions()[1]);
  EXPECT_LT((c1 - c0).norm(), 1e-3);
  EXPECT_LT(ib.energy(), 1e-10);
}

// The force handed to the fluid says which z planes it may be non-zero on (FaceField::support_z_*,
// which the momentum pass skips outside); every value outside them must be +0, and on a
// bounded z axis a small structure's support is a few planes, not the whole box.
class SupportCheckingFluid : public DampedFluid {
 public:
  using DampedFluid::DampedFluid;
  void advance(const FaceField& f, double dt) override {
    for (int d = 0; d < 3; ++d) {
      const auto m = grid().face_dims(d);
      const size_t plane = size_t(m[0]) * size_t(m[1]);
      for (int k = 0; k < m[2]; ++k) {
        const bool in = k >= f.support_z_lo && k <= f.support_z_hi;
        for (size_t i = 0; i < plane; ++i) {
          const double v = f.c[d][size_t(k) * plane + i];
          if (in) {
            nonzero_inside = nonzero_inside || v != 0.0;
          } else if (v != 0.0 || std::signbit(v)) {
            ++outside_violations;
          }
        }
      }
    }
    support_planes =
        std::max(support_planes, std::min(f.support_z_hi, grid().n[2]) - f.support_z_lo + 1);
    DampedFluid::advance(f, dt);
  }
  long outside_violations = 0;
  bool nonzero_inside = false;
  int support_planes = 0;
};

TEST(IBMethod, SpreadForceIsZeroOutsideItsSupport) {
  MacGrid g = periodic_box(16);
  g.n[2] = 48;  // z in [0, 3), bounded
  g.periodic[2] = false;
  SupportCheckingFluid fluid(g, 50.0);
  IBMethod ib(g, ghost_rules_of(fluid));
  add_spring_pair(ib, Vec3(0.40, 0.5, 1.30), Vec3(0.65, 0.52, 1.36));
  for (int n = 0; n < 20; ++n) ib.step(fluid, 0.005);
  EXPECT_EQ(fluid.outside_violations, 0);
  EXPECT_TRUE(fluid.nonzero_inside);
  EXPECT_GT(fluid.support_planes, 0);
  EXPECT_LT(fluid.support_planes, 20) << "of " << g.n[2] + 1 << " face planes";
}

TEST(IBMethod, LeavingTheBoxIsAGuardError) {
  MacGrid g = periodic_box(8);
  g.periodic = {false, true, true};
  DampedFluid fluid(g, 0.0);
  std::fill(fluid.u().c[0].begin(), fluid.u().c[0].end(), 1.0);
  IBMethod ib(g, ghost_rules_of(fluid));
  hv::Structure s;
  s.vertices = {Vec3(0.9, 0.5, 0.5)};
  StructureOptions opt;
  opt.name = "p";
  ib.add_structure(s, opt);
  EXPECT_THROW(for (int n = 0; n < 20; ++n) ib.step(fluid, 0.05), hv::GuardError);
}

TEST(IBMethod, RefusesAFluidOnAnotherGrid) {
  const MacGrid g = periodic_box(8);
  DampedFluid other(periodic_box(10), 0.0);
  IBMethod ib(g, ghost_rules_of(other));
  hv::Structure s;
  s.vertices = {Vec3(0.5, 0.5, 0.5)};
  StructureOptions opt;
  opt.name = "p";
  ib.add_structure(s, opt);
  EXPECT_THROW(ib.step(other, 0.01), std::invalid_argument);
}

// ---- YAML `structures:` section -------------------------------------------------------------

class StructuresYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hv_ib_yaml_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "files");
    hv::Structure s;
    s.name = "ring";
    for (int k = 0; k < 8; ++k)
      s.vertices.push_back(
          Vec3(0.5 + 0.2 * std::cos(k * M_PI / 4), 0.5 + 0.2 * std::sin(k * M_PI / 4), 0.5));
    for (int k = 0; k < 8; ++k)
      s.springs.push_back({k, (k + 1) % 8, 1.0, 0.1, k % 2 ? 2 : 3, {}, ""});
    for (auto& sp : s.springs)
      if (sp.i > sp.j) std::swap(sp.i, sp.j);
    s.targets = {{0, 5.0, 0.0}};
    hv::write_structure((dir_ / "files").string(), s);
    // A rigid "cage": every vertex a target; one vertex near a corner of the periodic box.
    hv::Structure c;
    c.name = "cage";
    c.vertices = {Vec3(0.3, 0.3, 0.3), Vec3(0.34, 0.3, 0.3), Vec3(0.02, 0.5, 0.98),
                  Vec3(0.7, 0.6, 0.5)};
    c.springs.push_back({0, 1, 1.0, 0.04, 0, {}, ""});
    for (int k = 0; k < 4; ++k) c.targets.push_back({k, 10.0, 0.0});
    hv::write_structure((dir_ / "files").string(), c);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<IBMethod> build(const std::string& yaml) {
    auto root = hv::ParamMap::load_string(yaml, "run.yaml");
    auto ib = IBMethod::from_params(root, fluid_, dir_.string());
    root.done();
    return ib;
  }
  fs::path dir_;
  DampedFluid fluid_{periodic_box(8), 1.0};
};

TEST_F(StructuresYaml, ReadsStructuresWithKernelRatesAndTransform) {
  auto ib = build(
      "structures:\n"
      "  - name: ring\n"
      "    dir: files\n"
      "    kernel: IB_4\n"
      "    b_circ: 57.4\n"
      "    b_rad: 22.4\n"
      "    transform:\n"
      "      translation_cm: [0.1, 0, 0]\n"
      "      rotation_axis: [0, 0, 1]\n"
      "      rotation_deg: 90\n"
      "    enable_targets: false\n");
  ASSERT_EQ(ib->structures().size(), 1u);
  const auto& r = ib->structure("ring");
  EXPECT_EQ(r.size(), 8u);
  EXPECT_EQ(r.kernel, Kernel::kIB4);
  EXPECT_EQ(r.n_springs, 8u);
  EXPECT_EQ(r.n_targets, 0u);
  // vertex 0 (0.7, 0.5, 0.5) rotated by 90 deg about z, then shifted by 0.1 in x
  EXPECT_LT((ib->positions()[0] - Vec3(-0.5 + 0.1, 0.7, 0.5)).norm(), 1e-12);
  ASSERT_EQ(ib->lagrangian_forces().spring_groups().size(), 2u);
}

TEST_F(StructuresYaml, ExponentialRatesFromTheValveManifest) {
  hv::ValveManifest m;
  m.name = "ring";
  m.N = 8;
  m.j_max = 8;
  m.k_max = 1;
  m.layers = 1;
  m.layer_offset = {0};
  m.n_vertices = 8;
  m.b_circ = 57.456509400487398;
  m.b_rad = 22.397200094241359;
  hv::write_manifest((dir_ / "files" / "valve.yaml").string(), m);
  auto ib = build("structures:\n  - name: ring\n    dir: files\n    manifest: files/valve.yaml\n");
  const auto& groups = ib->lagrangian_forces().spring_groups();
  ASSERT_EQ(groups.size(), 2u);
  for (const auto& g : groups) EXPECT_EQ(g.b, g.fn == 2 ? m.b_circ : m.b_rad);
}

// `hold: damping`: the rigid structure becomes no markers; the damping it asks for is
// kappa_factor x 0.25 rho/dt on exactly the DOFs within the radius of a placed vertex
// (brute force over every DOF with periodic images), and nothing else changes.
TEST_F(StructuresYaml, HeldStructureIsDampingNotMarkers) {
  auto ib = build(
      "structures:\n"
      "  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n"
      "  - name: cage\n    dir: files\n    hold: damping\n    hold_radius_h: 1.5\n    "
      "hold_kappa_factor: 10\n"
      "    transform:\n      translation_cm: [0.0, 0.0, 0.01]\n");
  EXPECT_EQ(ib->n_markers(), 8u);
  ASSERT_EQ(ib->structures().size(), 1u);
  ASSERT_EQ(ib->held_structures().size(), 1u);
  const HeldStructure& hs = ib->held_structures()[0];
  EXPECT_EQ(hs.name, "cage");
  ASSERT_EQ(hs.vertices.size(), 4u);
  EXPECT_LT((hs.vertices[2] - Vec3(0.02, 0.5, 0.99)).norm(), 1e-15);
  const MacGrid& g = fluid_.grid();
  EXPECT_DOUBLE_EQ(hs.radius_cm, 1.5 * g.h);
  const double rho = 1.0, dt = 0.01, kappa = 10 * 0.25 * rho / dt;
  DampingField k;  // empty: filled with zeros first
  const auto log = apply_held_damping(*ib, rho, dt, k);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("cage"), std::string::npos);
  size_t expected = 0, wrapped = 0;
  for (int d = 0; d < 3; ++d) {
    ASSERT_EQ(k[d].size(), g.n_faces(d));
    const auto m = g.face_dims(d);
    for (int kk = 0; kk < m[2]; ++kk)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) {
          const Vec3 x = g.face_position(d, i, j, kk);
          bool near = false;
          for (const Vec3& v : hs.vertices) {
            Vec3 r = x - v;
            for (int e = 0; e < 3; ++e) r[e] -= std::round(r[e]);  // unit periodic box
            if (r.norm() <= hs.radius_cm) {
              near = true;
              if ((x - v).norm() > hs.radius_cm) ++wrapped;
            }
          }
          const double kv = k[d][g.face_index(d, i, j, kk)];
          EXPECT_EQ(kv, near ? kappa : 0.0)
              << "component " << d << " DOF " << i << "," << j << "," << kk;
          expected += near;
        }
  }
  EXPECT_GT(expected, 20u);
  EXPECT_GT(wrapped, 0u);  // the corner vertex reaches across the periodic faces
  // A second application raises nothing; a stronger field already there is kept.
  EXPECT_EQ(hold_near_points(g, hs.vertices, hs.radius_cm, kappa, k), 0u);
  DampingField strong;
  for (int d = 0; d < 3; ++d) strong[d].assign(g.n_faces(d), 2 * kappa);
  EXPECT_EQ(hold_near_points(g, hs.vertices, hs.radius_cm, kappa, strong), 0u);
  for (int d = 0; d < 3; ++d)
    for (double v : strong[d]) ASSERT_EQ(v, 2 * kappa);
}

TEST_F(StructuresYaml, BadInputsNameFileLineAndKey) {
  struct Bad {
    const char* yaml;
    const char* expect;  // substring of the message
  };
  const Bad cases[] = {
      {"structures:\n  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n    kernal: "
       "IB_4\n",
       "run.yaml:6"},
      {"structures:\n  - name: ring\n    dir: files\n    kernel: IB_6\n", "run.yaml:4"},
      {"structures:\n  - name: ring\n    dir: nowhere\n", "structures[0].dir: no folder"},
      {"structures:\n  - name: ring\n    dir: files\n", "b_rad"},  // fn 2/3 springs, no rates
      {"structures:\n  - name: ring\n    dir: files\n    b_circ: -1\n", "run.yaml:4"},
      {"structures:\n  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n"
       "    transform:\n      translation_cm: [9, 0, 0]\n",
       "outside the fluid box"},
      {"structures:\n  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n"
       "  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n",
       "run.yaml:6"},
      {"structures:\n  - name: ring\n    dir: files\n    manifest: valve.yaml\n    b_circ: 1\n",
       "run.yaml:4"},
      // hold: damping needs every vertex a target (the ring has one); radius and choice checked
      {"structures:\n  - name: ring\n    dir: files\n    b_circ: 1\n    b_rad: 1\n    hold: "
       "damping\n",
       "vertex 1 is not a target point"},
      {"structures:\n  - name: cage\n    dir: files\n    hold: glue\n", "run.yaml:4"},
      {"structures:\n  - name: cage\n    dir: files\n    hold: damping\n    hold_radius_h: 0.1\n",
       "run.yaml:5"},
      {"structures:\n  - name: cage\n    dir: files\n    hold: damping\n    hold_kappa_factor: 0\n",
       "run.yaml:5"},
      {"structures:\n  - name: cage\n    dir: files\n    hold: damping\n"
       "    transform:\n      translation_cm: [9, 0, 0]\n",
       "outside the fluid box"},
  };
  // A periodic box accepts any position; use a bounded box for the "outside" case.
  MacGrid gb = periodic_box(8);
  gb.periodic = {false, false, false};
  DampedFluid bounded(gb, 1.0);
  for (const auto& c : cases) {
    auto root = hv::ParamMap::load_string(c.yaml, "run.yaml");
    try {
      auto ib = IBMethod::from_params(root, bounded, dir_.string());
      root.done();
      ADD_FAILURE() << "accepted:\n" << c.yaml;
    } catch (const hv::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    }
  }
}

}  // namespace
}  // namespace hv::fsi::ib
