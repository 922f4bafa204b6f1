// Lagrangian forces (fsi-spec.md §4.4): forces are minus the gradient of the stored energy,
// the exponential fibre laws at chosen strains, Newton's third law, targets.
#include "fsirun/ib/lagrangian_forces.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "common/structure_io.h"

namespace hv::fsi::ib {
namespace {

// Fibre rates of the reference valve (fsi-spec.md §3.1).
constexpr double kBCirc = 57.456509400487398;
constexpr double kBRad = 22.397200094241359;

std::vector<Vec3> random_points(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> X(n);
  for (auto& x : X) x = Vec3(u(rng), u(rng), u(rng));
  return X;
}

// A network of springs of one law whose lengths straddle the rest lengths (so both branches of
// the one-sided laws are exercised).
std::vector<hv::Spring> random_springs(const std::vector<Vec3>& X, int fn, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<hv::Spring> s;
  for (size_t i = 0; i < X.size(); ++i)
    for (size_t j = i + 1; j < X.size(); ++j) {
      if (u(rng) < 0.5) continue;
      hv::Spring sp;
      sp.i = int(i);
      sp.j = int(j);
      sp.fn = fn;
      const double R = (X[j] - X[i]).norm();
      sp.rest = R * (fn == 2   ? 0.9 + 0.15 * u(rng)
                     : fn == 3 ? 0.85 + 0.25 * u(rng)
                               : 0.7 + 0.6 * u(rng));
      sp.kappa = fn == 0 ? 10.0 + 90.0 * u(rng) : 0.1 + u(rng);
      s.push_back(sp);
    }
  return s;
}

double fd_error(LagrangianForces& lf, std::vector<Vec3> X) {
  std::vector<Vec3> F;
  lf.compute(X, {}, F);
  const double eps = 1e-6;
  double err = 0.0, scale = 0.0;
  for (size_t k = 0; k < X.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const double x0 = X[k][d];
      X[k][d] = x0 + eps;
      const double ep = lf.energy(X);
      X[k][d] = x0 - eps;
      const double em = lf.energy(X);
      X[k][d] = x0;
      const double fd = -(ep - em) / (2 * eps);  // F = -dE/dX
      err = std::max(err, std::fabs(fd - F[k][d]));
      scale = std::max(scale, std::fabs(F[k][d]));
    }
  return err / scale;
}

TEST(LagrangianForces, SpringForceIsMinusEnergyGradient) {
  for (int fn : {0, 2, 3, 4}) {
    auto X = random_points(12, 1 + fn);
    LagrangianForces lf;
    lf.add_springs(random_springs(X, fn, 7 + fn), 0, kBCirc, kBRad, "test");
    ASSERT_GT(lf.n_springs(), 10u);
    const double e = fd_error(lf, X);
    std::printf("fn %d: max |F + dE/dX| / max|F| = %.2e (central differences, eps 1e-6)\n", fn, e);
    EXPECT_LT(e, 1e-6) << "fn " << fn;
  }
}

TEST(LagrangianForces, BeamAndTargetForcesAreMinusEnergyGradient) {
  auto X = random_points(8, 3);
  LagrangianForces lf;
  std::vector<hv::Beam> beams;
  for (int m = 1; m < 7; ++m) {
    hv::Beam b;
    b.prev = m - 1, b.master = m, b.next = m + 1, b.bend = 3.0 + m;
    b.has_curvature = (m % 2 == 0);
    b.curvature = Vec3(0.01, -0.02, 0.03);
    beams.push_back(b);
  }
  lf.add_beams(beams, 0);
  auto X0 = X;
  X0[2] += Vec3(0.1, 0.2, -0.1);
  lf.add_targets({{2, 5.0, 0.0}, {5, 7.0, 0.0}}, 0, X0);
  const double e = fd_error(lf, X);
  EXPECT_LT(e, 1e-6);
}

TEST(LagrangianForces, ExponentialLawsAtChosenStrains) {
  // T = kappa (exp(b E) - 1) with the reference rates; reference values from Python's math.exp.
  EXPECT_NEAR(LagrangianForces::tension(2, 2.5, 0.1, kBCirc, 0.1 * 1.15), 13829.875054012486,
              1e-9 * 13829.9);
  EXPECT_NEAR(LagrangianForces::tension(3, 2.5, 0.1, kBRad, 0.1 * 1.54), 447205.36271334346,
              1e-9 * 447205.4);
  // slack fibres carry no load; the rest length is the zero of every law
  EXPECT_EQ(LagrangianForces::tension(2, 2.5, 0.1, kBCirc, 0.099), 0.0);
  EXPECT_EQ(LagrangianForces::tension(3, 2.5, 0.1, kBRad, 0.05), 0.0);
  EXPECT_EQ(LagrangianForces::tension(2, 2.5, 0.1, kBCirc, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(LagrangianForces::tension(0, 4.0, 0.1, 0.0, 0.15), 4.0 * 0.05);
  EXPECT_DOUBLE_EQ(LagrangianForces::tension(4, 4.0, 0.1, 0.0, 0.05), -2.0);
  EXPECT_EQ(LagrangianForces::tension(4, 4.0, 0.1, 0.0, 0.15), 0.0);
  // small strain: T/kappa = b E + (b E)^2 / 2 + O(E^3)  (the linear modulus is kappa b)
  const double E = 1e-7;
  EXPECT_NEAR(LagrangianForces::tension(2, 1.0, 1.0, kBCirc, 1.0 + E) / E,
              kBCirc + kBCirc * kBCirc * E / 2, 1e-6);
}

TEST(LagrangianForces, SpringPairForcesObeyNewtonsThirdLaw) {
  auto X = random_points(30, 9);
  LagrangianForces lf;
  for (int fn : {0, 2, 3}) lf.add_springs(random_springs(X, fn, 20 + fn), 0, kBCirc, kBRad, "t");
  std::vector<Vec3> F;
  lf.compute(X, {}, F);
  Vec3 total = Vec3::Zero(), torque = Vec3::Zero();
  double scale = 0.0;
  for (size_t k = 0; k < X.size(); ++k)
    total += F[k], torque += X[k].cross(F[k]), scale += F[k].norm();
  std::printf("springs: |sum F| / sum|F| = %.2e, |sum X x F| / sum|F| = %.2e\n",
              total.norm() / scale, torque.norm() / scale);
  EXPECT_LT(total.norm(), 1e-14 * scale);
  EXPECT_LT(torque.norm(), 1e-14 * scale);
  // and a single linear spring pulls its ends together with T = kappa (R - L0)
  LagrangianForces one;
  one.add_springs({{0, 1, 3.0, 0.5, 0, {}, ""}}, 0, 0, 0, "one");
  std::vector<Vec3> Y = {Vec3(0, 0, 0), Vec3(0.8, 0, 0)};
  one.compute(Y, {}, F);
  EXPECT_NEAR(F[0][0], 3.0 * 0.3, 1e-15);
  EXPECT_NEAR(F[1][0], -3.0 * 0.3, 1e-15);
}

TEST(LagrangianForces, TargetSpringAndDamping) {
  std::vector<Vec3> X0 = {Vec3(1, 2, 3), Vec3(0, 0, 0)};
  LagrangianForces lf;
  lf.add_targets({{0, 100.0, 2.0}}, 0, X0);
  std::vector<Vec3> X = {Vec3(1.1, 2, 2.8), Vec3(5, 5, 5)}, U = {Vec3(0.5, -1, 0), Vec3(1, 1, 1)},
                    F;
  lf.compute(X, U, F);
  // F = kappa (X_target - X) - eta U
  EXPECT_TRUE(F[0].isApprox(100.0 * Vec3(-0.1, 0, 0.2) - 2.0 * Vec3(0.5, -1, 0), 1e-14));
  EXPECT_EQ(F[1], Vec3::Zero());
}

TEST(LagrangianForces, RejectsUnsupportedAndIllPosedSprings) {
  LagrangianForces lf;
  EXPECT_THROW(lf.add_springs({{0, 1, 1.0, 0.5, 1, {}, ""}}, 0, 1, 1, "s"), std::invalid_argument);
  EXPECT_THROW(lf.add_springs({{0, 1, 1.0, 0.0, 2, {}, ""}}, 0, 1, 1, "s"), std::invalid_argument);
  EXPECT_THROW(lf.add_springs({{0, 1, 1.0, 0.5, 3, {}, ""}}, 0, 1, 0, "s"), std::invalid_argument);
  EXPECT_NO_THROW(lf.add_springs({{0, 1, 1.0, 0.5, 2, {}, ""}}, 0, 1, 0, "s"));
}

TEST(LagrangianForces, DeterministicAcrossThreadCounts) {
  auto X = random_points(300, 5);  // > 20,000 springs per law: the parallel branch runs
  LagrangianForces lf;
  for (int fn : {0, 2, 3}) lf.add_springs(random_springs(X, fn, 30 + fn), 0, kBCirc, kBRad, "t");
  std::vector<Vec3> F1, F2;
  omp_set_num_threads(1);
  lf.compute(X, {}, F1);
  omp_set_num_threads(2);
  lf.compute(X, {}, F2);
  EXPECT_EQ(F1, F2);
}

}  // namespace
}  // namespace hv::fsi::ib
