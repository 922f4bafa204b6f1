// Crank-Nicolson viscosity on a periodic box (fsirun/fluid/periodic_helmholtz.h):
// - a single divergence-free Fourier mode in Stokes flow decays per step by exactly the discrete
//   Crank-Nicolson factor (1 - nu dt lambda / 2) / (1 + nu dt lambda / 2), lambda the 7-point
//   Laplacian's eigenvalue, at nu dt / h^2 = 0.5 where the explicit scheme is refused;
// - Taylor-Green with convection: CN and explicit AB2 agree to O(dt^2) at a stable dt;
// - what it refuses: a non-periodic box, a damping field, and the YAML paths to both.
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "common/params.h"
#include "fluid_test_util.h"
#include "fsirun/run/run_file.h"

namespace hv::fsi {
namespace {

using test::periodic;

std::array<FaceCondition, 6> all_periodic() {
  return {periodic(), periodic(), periodic(), periodic(), periodic(), periodic()};
}

TEST(CrankNicolson, SingleModeDecaysByTheExactDiscreteFactor) {
  const auto faces = all_periodic();
  const double h = 0.1;
  const MacGrid g = test::make_grid({16, 8, 12}, h, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FluidProperties fp;
  fp.stokes = true;
  fp.crank_nicolson = true;
  NavierStokes ns(g, bc, fp);
  const double nu = fp.mu / fp.rho, dt = 0.5 * h * h / nu;  // nu dt / h^2 = 0.5 > 1/12
  const double ly = g.n[1] * h;
  // u_x = sin(2 pi y / L_y): divergence-free, an eigenvector of the discrete Laplacian.
  auto& u = ns.mutable_state().u;
  const auto m = g.face_dims(0);
  for (int k = 0; k < m[2]; ++k)
    for (int j = 0; j < m[1]; ++j)
      for (int i = 0; i < m[0]; ++i)
        u.c[0][g.face_index(0, i, j, k)] = std::sin(2 * M_PI * g.face_position(0, i, j, k)[1] / ly);
  const double lambda = (2.0 - 2.0 * std::cos(2 * M_PI / g.n[1])) / (h * h);
  const double factor = (1.0 - 0.5 * nu * dt * lambda) / (1.0 + 0.5 * nu * dt * lambda);
  const int steps = 10;
  for (int s = 0; s < steps; ++s) ns.advance(dt);
  const double amp = std::pow(factor, steps);
  double err = 0.0, other = 0.0;
  for (int k = 0; k < m[2]; ++k)
    for (int j = 0; j < m[1]; ++j)
      for (int i = 0; i < m[0]; ++i) {
        const double exact = amp * std::sin(2 * M_PI * g.face_position(0, i, j, k)[1] / ly);
        err = std::max(err, std::abs(u.c[0][g.face_index(0, i, j, k)] - exact));
      }
  for (int d = 1; d < 3; ++d)
    for (double v : u.c[d]) other = std::max(other, std::abs(v));
  std::cout << "CN single mode: factor " << factor << " per step, max error after " << steps
            << " steps " << err << " (amplitude " << amp << "), max |v|,|w| " << other << "\n";
  EXPECT_LT(err, 1e-13 * amp);
  EXPECT_LT(other, 1e-13 * amp);
  // The explicit scheme refuses this step.
  FluidProperties fe = fp;
  fe.crank_nicolson = false;
  NavierStokes ne(g, bc, fe);
  EXPECT_THROW(ne.advance(dt), hv::GuardError);
}

// Taylor-Green in x-y (two cells in z), with the default convection: at a stable dt the two
// viscous schemes differ by O(dt^2) (both are second order in time), checked by halving dt.
double cn_minus_explicit(double dt_over_h) {
  const auto faces = all_periodic();
  const int n = 32;
  const double h = 2 * M_PI / n;
  const MacGrid g = test::make_grid({n, n, 2}, h, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  auto run = [&](bool cn) {
    FluidProperties fp;
    fp.crank_nicolson = cn;
    NavierStokes ns(g, bc, fp);
    auto& u = ns.mutable_state().u;
    for (int d = 0; d < 2; ++d) {
      const auto m = g.face_dims(d);
      for (int k = 0; k < m[2]; ++k)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            const auto x = g.face_position(d, i, j, k);
            u.c[d][g.face_index(d, i, j, k)] =
                d == 0 ? std::sin(x[0]) * std::cos(x[1]) : -std::cos(x[0]) * std::sin(x[1]);
          }
    }
    const double dt = dt_over_h * h;
    const int steps = int(std::lround(0.5 / dt));
    for (int s = 0; s < steps; ++s) ns.advance(dt);
    return ns.state().u;
  };
  const FaceField a = run(true), b = run(false);
  double diff = 0.0;
  for (int d = 0; d < 3; ++d)
    for (size_t i = 0; i < a.c[d].size(); ++i)
      diff = std::max(diff, std::abs(a.c[d][i] - b.c[d][i]));
  return diff;
}

TEST(CrankNicolson, AgreesWithExplicitToSecondOrderInDt) {
  const double d1 = cn_minus_explicit(0.04), d2 = cn_minus_explicit(0.02);
  const double order = std::log2(d1 / d2);
  std::cout << "Taylor-Green, max |u_CN - u_explicit| at t = 0.5: " << d1 << " (dt = 0.04 h), "
            << d2 << " (0.02 h): order " << order << "\n";
  EXPECT_GT(d1, 0.0);
  EXPECT_GT(order, 1.8);
}

TEST(CrankNicolson, RefusesNonPeriodicBoxesAndDamping) {
  std::array<FaceCondition, 6> walls;
  for (auto& f : walls) f = test::wall();
  const MacGrid gw = test::make_grid({8, 8, 8}, 0.1, {0, 0, 0}, walls);
  FluidProperties fp;
  fp.crank_nicolson = true;
  EXPECT_THROW(NavierStokes(gw, BoxBoundary(gw, walls), fp), std::invalid_argument);
  const auto faces = all_periodic();
  const MacGrid g = test::make_grid({8, 8, 8}, 0.1, {0, 0, 0}, faces);
  NavierStokes ns(g, BoxBoundary(g, faces), fp);
  EXPECT_NO_THROW(ns.set_damping(0, std::vector<double>(g.n_faces(0), 0.0)));
  EXPECT_THROW(ns.set_damping(0, std::vector<double>(g.n_faces(0), 1.0)), std::invalid_argument);
}

TEST(CrankNicolson, RunYamlKeyAndItsBadInputs) {
  const std::string box = "box: {lo_cm: [0, 0, 0], cells: [8, 8, 8], h_cm: 0.1}\n";
  const std::string per =
      "faces:\n  x_lo: {kind: periodic}\n  x_hi: {kind: periodic}\n  y_lo: {kind: periodic}\n"
      "  y_hi: {kind: periodic}\n  z_lo: {kind: periodic}\n  z_hi: {kind: periodic}\n";
  const std::string time = "time: {dt_s: 0.2, steps: 2}\n";  // nu dt / h^2 = 0.8
  {
    auto root =
        ParamMap::load_string(box + per + "fluid: {viscous: crank_nicolson}\n" + time, "run.yaml");
    const RunConfig c = RunFile::parse(std::move(root)).run;
    EXPECT_TRUE(c.fluid.crank_nicolson);
  }
  struct Bad {
    std::string yaml, expect;
  };
  const std::string walls =
      "faces:\n  x_lo: {kind: velocity}\n  x_hi: {kind: velocity}\n  y_lo: {kind: periodic}\n"
      "  y_hi: {kind: periodic}\n  z_lo: {kind: periodic}\n  z_hi: {kind: periodic}\n";
  const Bad cases[] = {
      {box + per + "fluid: {viscous: implicit}\n" + time, "run.yaml:9"},
      {box + walls + "fluid: {viscous: crank_nicolson}\n" + time, "every axis periodic"},
      {box + per + "fluid: {viscous: explicit}\n" + time, "dt_s"},
      {box + per + "fluid: {viscous: crank_nicolson}\n" + time +
           "damping:\n  outside_cylinder: {axis: 0, centre_cm: [0, 0.4, 0.4], radius_cm: 0.3}\n",
       "takes no damping"},
  };
  for (const auto& c : cases) {
    try {
      auto root = ParamMap::load_string(c.yaml, "run.yaml");
      (void)RunFile::parse(std::move(root));
      ADD_FAILURE() << "accepted:\n" << c.yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hv::fsi
