// The transform solve inverts the 7-point operator exactly (to round-off) for every per-axis
// condition, checked against an independent stencil application (PressureSolver::apply).
#include "fsirun/fluid/pressure_transform.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "fluid_test_util.h"
#include "fsirun/fluid/deterministic_sum.h"
#include "fsirun/fluid/pressure_solver.h"

namespace hv::fsi {
namespace {

FaceCondition side(char c) {
  return c == 'P' ? test::periodic() : c == 'N' ? test::wall() : test::traction(0.0);
}

// Solves A x = b with the transform and returns max |A x - b| / max |b|.
double residual_for(const std::string& spec) {  // e.g. "PPNNDN": (-x,+x,-y,+y,-z,+z)
  std::array<FaceCondition, 6> faces;
  for (int f = 0; f < 6; ++f) faces[f] = side(spec[f]);
  const MacGrid g = test::make_grid({12, 10, 8}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  PressureSolver ps(g, bc);
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> dist(-1, 1);
  const size_t n = g.n_cells();
  std::vector<double> b(n), x(n, 0.0), ax(n);
  for (auto& v : b) v = dist(gen);
  CellField r(n);
  for (size_t c = 0; c < n; ++c) r[c] = -b[c];  // L phi = r  <=>  A phi = -r = b
  const bool singular = spec.find('D') == std::string::npos;
  if (singular) {
    const double mean = deterministic_sum(b.data(), n) / n;
    for (size_t c = 0; c < n; ++c) b[c] -= mean, r[c] = -b[c];
  }
  CellField phi(n, 0.0);
  ps.solve(r, phi, bc);
  ps.apply(phi.data(), ax.data());
  double err = 0, bmax = 0;
  for (size_t c = 0; c < n; ++c) {
    err = std::max(err, std::abs(ax[c] - b[c]));
    bmax = std::max(bmax, std::abs(b[c]));
  }
  return err / bmax;
}

TEST(FluidPressureTransform, InvertsEveryAxisCondition) {
  for (const char* spec :
       {"PPPPPP", "NNNNNN", "DDDDDD", "NDNDND", "DNDNDN", "PPNNDD", "DDPPNN", "NDPPDN"}) {
    const double r = residual_for(spec);
    EXPECT_LT(r, 1e-12) << spec;
    std::cout << "transform residual " << spec << ": " << r << "\n";
  }
}

// Mixed face (one opening in the +x wall, traction on -x): the capacitance solve and PCG
// with either preconditioner all invert the true operator to round-off.
TEST(FluidPressureTransform, MixedFaceSolversAreExact) {
  struct Variant {
    const char* name;
    MixedFaceMethod method;
    bool as_wall;
  };
  for (const Variant v : {Variant{"capacitance", MixedFaceMethod::kCapacitance, true},
                          Variant{"PCG, wall preconditioner", MixedFaceMethod::kPcg, true},
                          Variant{"PCG, traction preconditioner", MixedFaceMethod::kPcg, false}}) {
    std::array<FaceCondition, 6> faces{
        test::traction(0), test::mixed({test::circle_opening(0.5, 0.4, 0.25, 0)}),
        test::wall(),      test::wall(),
        test::wall(),      test::wall()};
    const MacGrid g = test::make_grid({16, 10, 8}, 0.1, {0, 0, 0}, faces);
    BoxBoundary bc(g, faces);
    PressureSolverOptions opt;
    opt.method = v.method;
    opt.mixed_as_wall = v.as_wall;
    PressureSolver ps(g, bc, opt);
    EXPECT_EQ(ps.capacitance(), v.method == MixedFaceMethod::kCapacitance) << v.name;
    EXPECT_EQ(ps.iterative(), v.method == MixedFaceMethod::kPcg) << v.name;
    const size_t n = g.n_cells();
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> dist(-1, 1);
    CellField r(n), phi(n, 0.0);
    std::vector<double> ax(n);
    for (auto& x : r) x = dist(gen);
    const auto rep = ps.solve(r, phi, bc);
    ps.apply(phi.data(), ax.data());
    double err = 0, rmax = 0;
    for (size_t c = 0; c < n; ++c)
      err = std::max(err, std::abs(ax[c] + r[c])), rmax = std::max(rmax, std::abs(r[c]));
    EXPECT_LT(err / rmax, 1e-11) << v.name;
    if (v.method == MixedFaceMethod::kPcg) {
      EXPECT_GT(rep.iterations, 0);
      EXPECT_LT(rep.iterations, 60);
    }
    std::cout << "mixed face, " << v.name << ": max |A phi - b| / max |b| = " << err / rmax << ", "
              << rep.iterations << " iterations, capacitance size " << ps.capacitance_size()
              << "\n";
  }
}

// The separable (eigenvector-sum) capacitance matrix equals the one built from k 3-D
// transform solves: two openings on two faces (+x, +z), lower faces traction.
// forward_unscaled then the division by the eigenvalues (what the capacitance solve does, row
// by row) gives forward_scaled's spectrum bit for bit; a singular operator is refused.
TEST(FluidPressureTransform, UnscaledForwardThenDivisionEqualsScaledForward) {
  const std::array<int, 3> n = {8, 6, 10};
  const std::array<AxisBc, 3> bc = {AxisBc::kNeumannDirichlet, AxisBc::kNeumannNeumann,
                                    AxisBc::kDirichletNeumann};
  for (bool type4 : {true, false}) {
    TransformPoisson a(n, 0.1, bc, false, false, type4), b(n, 0.1, bc, false, false, type4);
    const size_t cells = size_t(n[0]) * n[1] * n[2];
    std::vector<double> r(cells);
    for (size_t c = 0; c < cells; ++c) r[c] = std::sin(0.37 * double(c));
    a.forward_scaled(r.data());
    b.forward_unscaled(r.data());
    for (size_t c = 0; c < cells; ++c) b.spectrum()[c] *= b.scaled_inverse()[c];
    EXPECT_EQ(std::memcmp(a.spectrum(), b.spectrum(), cells * sizeof(double)), 0)
        << "type4 " << type4;
  }
  TransformPoisson s(n, 0.1,
                     {AxisBc::kNeumannNeumann, AxisBc::kNeumannNeumann, AxisBc::kNeumannNeumann});
  std::vector<double> r(size_t(n[0]) * n[1] * n[2], 1.0);
  EXPECT_THROW(s.forward_unscaled(r.data()), std::logic_error);
}

TEST(FluidPressureTransform, SeparableCapacitanceMatchesTransformBuilt) {
  std::array<FaceCondition, 6> faces{
      test::traction(0), test::mixed({test::circle_opening(0.5, 0.4, 0.25, 3)}),
      test::traction(0), test::wall(),
      test::traction(0), test::mixed({test::circle_opening(0.8, 0.5, 0.3, 1)})};
  const MacGrid g = test::make_grid({16, 10, 8}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  PressureSolverOptions fast, ref;
  fast.method = ref.method = MixedFaceMethod::kCapacitance;
  ref.capacitance_by_transforms = true;
  PressureSolver a(g, bc, fast), b(g, bc, ref);
  ASSERT_GT(a.capacitance_size(), 10u);
  const size_t n = g.n_cells();
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> dist(-1, 1);
  CellField r(n), pa(n, 0.0), pb(n, 0.0);
  for (auto& x : r) x = dist(gen);
  a.solve(r, pa, bc);
  b.solve(r, pb, bc);
  double d = 0, m = 0;
  for (size_t c = 0; c < n; ++c)
    d = std::max(d, std::abs(pa[c] - pb[c])), m = std::max(m, std::abs(pb[c]));
  std::cout << "separable vs transform-built capacitance: max |dphi| / max |phi| = " << d / m
            << " (k = " << a.capacitance_size() << ")\n";
  EXPECT_LT(d / m, 1e-12);
  std::vector<double> ax(n);
  a.apply(pa.data(), ax.data());
}

// The capacitance correction applied in the spectrum (one forward and one backward transform)
// equals the two-solve form and inverts the true operator, with openings on three faces of
// three axes (+x, the lower y face, +z) and nonzero opening pressures.
TEST(FluidPressureTransform, SpectralCapacitanceCorrectionEqualsTwoSolves) {
  std::array<FaceCondition, 6> faces{test::traction(0),
                                     test::mixed({test::circle_opening(0.5, 0.4, 0.25, 3)}),
                                     test::mixed({test::circle_opening(0.7, 0.4, 0.3, -2)}),
                                     test::wall(),
                                     test::traction(0),
                                     test::mixed({test::circle_opening(0.8, 0.5, 0.3, 1)})};
  const MacGrid g = test::make_grid({16, 10, 8}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  PressureSolverOptions one, two;
  one.method = two.method = MixedFaceMethod::kCapacitance;
  two.capacitance_two_solves = true;
  PressureSolver a(g, bc, one), b(g, bc, two);
  ASSERT_GT(a.capacitance_size(), 20u);
  const size_t n = g.n_cells();
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> dist(-1, 1);
  CellField r(n), pa(n, 0.0), pb(n, 0.0), zero(n, 0.0), p0(n, 0.0);
  for (auto& x : r) x = dist(gen);
  a.solve(r, pa, bc);
  b.solve(r, pb, bc);
  double d = 0, m = 0;
  for (size_t c = 0; c < n; ++c)
    d = std::max(d, std::abs(pa[c] - pb[c])), m = std::max(m, std::abs(pb[c]));
  std::cout << "spectral vs two-solve capacitance correction: max |dphi| / max |phi| = " << d / m
            << " (k = " << a.capacitance_size() << ")\n";
  EXPECT_LT(d / m, 1e-13);
  // A phi = b = -r + b_0, where b_0 = A phi_0 carries the opening pressures (phi_0 solves the
  // problem with r = 0); relative to max |b|.
  a.solve(zero, p0, bc);
  std::vector<double> ax(n), b0(n);
  a.apply(pa.data(), ax.data());
  a.apply(p0.data(), b0.data());
  double err = 0, bmax = 0;
  for (size_t c = 0; c < n; ++c)
    err = std::max(err, std::abs(ax[c] - (b0[c] - r[c]))),
    bmax = std::max(bmax, std::abs(b0[c] - r[c]));
  std::cout << "spectral capacitance correction: max |A phi - b| / max |b| = " << err / bmax
            << "\n";
  EXPECT_LT(err / bmax, 1e-13);
  double p0max = 0;
  for (double v : p0) p0max = std::max(p0max, std::abs(v));
  EXPECT_GT(p0max, 0.5);  // the opening pressures reach the solution
}

// With every axis Dirichlet-Neumann (lower faces traction, openings in the upper faces of all
// three axes) the transform is the type-IV one and the correction runs fused into its passes:
// bit-identical to the same work in sweeps of its own, equal to the two-solve form.
TEST(FluidPressureTransform, FusedSpectralCorrectionIsBitIdenticalToUnfused) {
  std::array<FaceCondition, 6> faces{
      test::traction(0), test::mixed({test::circle_opening(0.5, 0.4, 0.25, 3)}),
      test::traction(0), test::mixed({test::circle_opening(0.8, 0.4, 0.3, -2)}),
      test::traction(0), test::mixed({test::circle_opening(0.8, 0.5, 0.3, 1)})};
  const MacGrid g = test::make_grid({16, 10, 8}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  PressureSolverOptions fused, unfused, two;
  fused.method = unfused.method = two.method = MixedFaceMethod::kCapacitance;
  unfused.capacitance_unfused = true;
  two.capacitance_two_solves = true;
  PressureSolver a(g, bc, fused), b(g, bc, unfused), c(g, bc, two);
  ASSERT_GT(a.capacitance_size(), 20u);
  const size_t n = g.n_cells();
  std::mt19937_64 gen(29);
  std::uniform_real_distribution<double> dist(-1, 1);
  CellField r(n), pa(n, 0.0), pb(n, 0.0), pc(n, 0.0);
  for (auto& x : r) x = dist(gen);
  a.solve(r, pa, bc);
  b.solve(r, pb, bc);
  c.solve(r, pc, bc);
  EXPECT_EQ(pa, pb);
  double d = 0, m = 0;
  for (size_t i = 0; i < n; ++i)
    d = std::max(d, std::abs(pa[i] - pc[i])), m = std::max(m, std::abs(pc[i]));
  std::cout << "fused type-IV capacitance vs two solves: max |dphi| / max |phi| = " << d / m
            << "\n";
  EXPECT_LT(d / m, 1e-13);
}

}  // namespace
}  // namespace hv::fsi
