// Spreading / interpolation on the MAC grid: adjointness with every kind of box face, total
// force and torque, OpenMP determinism (validation.md "Adjointness").
#include "fsirun/ib/spread_interpolate.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace hv::fsi::ib {
namespace {

using Vec = Eigen::Vector3d;

MacGrid make_grid(std::array<bool, 3> periodic) {
  MacGrid g;
  g.n = {12, 10, 21};
  g.lo = {-0.3, 0.2, 1.0};
  g.h = 0.05;
  g.periodic = periodic;
  return g;
}

// Wall (Dirichlet) everywhere except periodic axes; traction_axis >= 0 makes both faces of that
// axis traction faces: even for its normal component, odd for the tangential ones.
GhostRules make_rules(const MacGrid& g, int traction_axis) {
  GhostRules r;
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e)
      for (int s = 0; s < 2; ++s) {
        if (g.periodic[e])
          r[d][e][s] = GhostRule::kPeriodic;
        else if (e == traction_axis && d == e)
          r[d][e][s] = GhostRule::kEven;
        else
          r[d][e][s] = GhostRule::kOdd;
      }
  return r;
}

// Markers anywhere in the box, some exactly on faces and corners (the valve rings lie on faces).
std::vector<Vec> random_markers(const MacGrid& g, size_t n, unsigned seed, double margin = 0.0) {
  std::mt19937_64 rng(seed);
  const auto hi = g.hi();
  std::vector<Vec> X(n);
  for (size_t k = 0; k < n; ++k)
    for (int e = 0; e < 3; ++e) {
      const double lo = g.lo[e] + margin, up = hi[e] - margin;
      std::uniform_real_distribution<double> u(lo, up);
      X[k][e] = u(rng);
      if (margin == 0.0 && k % 17 == size_t(e)) X[k][e] = (k % 2) ? hi[e] : g.lo[e];
    }
  return X;
}

std::vector<Vec> random_vectors(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  std::vector<Vec> F(n);
  for (auto& f : F) f = Vec(nd(rng), nd(rng), nd(rng));
  return F;
}

FaceField random_field(const MacGrid& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  FaceField u;
  u.resize(g);
  for (auto& a : u.c)
    for (auto& v : a) v = nd(rng);
  return u;
}

// u_d at face (i, j, k) of component d = value(d, i, j, k).
template <class Value>
FaceField face_field(const MacGrid& g, Value value) {
  FaceField u;
  u.resize(g);
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) u.c[d][g.face_index(d, i, j, k)] = value(d, i, j, k);
  }
  return u;
}

double dot(const FaceField& a, const FaceField& b) {
  double s = 0.0;
  for (int d = 0; d < 3; ++d)
    for (size_t i = 0; i < a.c[d].size(); ++i) s += a.c[d][i] * b.c[d][i];
  return s;
}

struct Case {
  const char* name;
  std::array<bool, 3> periodic;
  int traction_axis;
};

class Adjoint : public ::testing::TestWithParam<std::tuple<Case, Kernel>> {};

TEST_P(Adjoint, InterpolationIsTransposeOfSpreading) {
  const auto [c, kernel] = GetParam();
  const MacGrid g = make_grid(c.periodic);
  SpreadInterpolate t(g, make_rules(g, c.traction_axis));
  const size_t n = 2000;
  auto X = random_markers(g, n, 7);
  // periodic axes: let some markers sit outside the box (they wrap)
  for (int e = 0; e < 3; ++e)
    if (g.periodic[e]) X[5][e] += 3.3 * g.n[e] * g.h, X[6][e] -= 1.7 * g.n[e] * g.h;
  t.prepare(X, std::vector<Kernel>(n, kernel));
  const auto F = random_vectors(n, 11);
  const FaceField u = random_field(g, 13);
  FaceField f;
  f.resize(g);
  t.spread(F, f);
  std::vector<Vec> U;
  t.interpolate(u, U);
  double lhs = 0.0, nU = 0.0, nF = 0.0;  // <J u, F>
  for (size_t k = 0; k < n; ++k)
    lhs += U[k].dot(F[k]), nU += U[k].squaredNorm(), nF += F[k].squaredNorm();
  const double rhs = dot(u, f) * g.h * g.h * g.h;  // <u, S F> h^3
  const double rel = std::fabs(lhs - rhs) / std::sqrt(nU * nF);
  std::printf("%s %s: <Ju,F> = %.15e, <u,SF>h^3 = %.15e, relative difference %.2e\n", c.name,
              kernel_name(kernel).c_str(), lhs, rhs, rel);
  EXPECT_LT(rel, 1e-13);
}

const Case kCases[] = {
    {"periodic", {true, true, true}, -1},
    {"walls", {false, false, false}, -1},
    {"traction_z_walls_xy", {false, false, false}, 2},
    {"traction_x_periodic_z", {false, false, true}, 0},
    {"periodic_x_traction_y", {true, false, false}, 1},
};

INSTANTIATE_TEST_SUITE_P(AllFaces, Adjoint,
                         ::testing::Combine(::testing::ValuesIn(kCases),
                                            ::testing::Values(Kernel::kIB4, Kernel::kIB5)));

TEST(Spread, PreservesTotalForcePeriodic) {
  for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
    const MacGrid g = make_grid({true, true, true});
    SpreadInterpolate t(g, make_rules(g, -1));
    const size_t n = 500;
    auto X = random_markers(g, n, 3);
    t.prepare(X, std::vector<Kernel>(n, kernel));
    const auto F = random_vectors(n, 5);
    FaceField f;
    f.resize(g);
    t.spread(F, f);
    Vec total_L = Vec::Zero(), total_E = Vec::Zero();
    for (auto& Fk : F) total_L += Fk;
    for (int d = 0; d < 3; ++d)
      for (double v : f.c[d]) total_E[d] += v * g.h * g.h * g.h;
    const double err = (total_E - total_L).norm() / total_L.norm();
    std::printf("%s total force: relative error %.2e\n", kernel_name(kernel).c_str(), err);
    EXPECT_LT(err, 1e-13);
  }
}

TEST(Spread, PreservesTorqueAwayFromWalls) {
  for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
    const MacGrid g = make_grid({false, false, false});
    SpreadInterpolate t(g, make_rules(g, -1));
    const size_t n = 400;
    auto X = random_markers(g, n, 21, 3.01 * g.h);  // kernel support stays inside the box
    t.prepare(X, std::vector<Kernel>(n, kernel));
    const auto F = random_vectors(n, 23);
    FaceField f;
    f.resize(g);
    t.spread(F, f);
    Vec force_L = Vec::Zero(), torque_L = Vec::Zero(), force_E = Vec::Zero(),
        torque_E = Vec::Zero();
    for (size_t k = 0; k < n; ++k) force_L += F[k], torque_L += X[k].cross(F[k]);
    const double h3 = g.h * g.h * g.h;
    for (int d = 0; d < 3; ++d) {
      const auto m = g.face_dims(d);
      for (int k = 0; k < m[2]; ++k)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            const double v = f.c[d][g.face_index(d, i, j, k)] * h3;
            Vec fv = Vec::Zero();
            fv[d] = v;
            force_E += fv;
            torque_E += g.face_position(d, i, j, k).cross(fv);
          }
    }
    const double ef = (force_E - force_L).norm() / force_L.norm();
    const double et = (torque_E - torque_L).norm() / torque_L.norm();
    std::printf("%s walls, markers >= 3h inside: force error %.2e, torque error %.2e\n",
                kernel_name(kernel).c_str(), ef, et);
    EXPECT_LT(ef, 1e-13);
    EXPECT_LT(et, 1e-12);
  }
}

TEST(Interpolate, ReproducesLinearFieldsAwayFromWalls) {
  // Zero first moment: J of a linear field is exact (both kernels; a set of IB_4 markers only
  // takes interpolate_range_ib4).
  for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
    SCOPED_TRACE(kernel_name(kernel));
    const MacGrid g = make_grid({false, false, false});
    SpreadInterpolate t(g, make_rules(g, -1));
    const size_t n = 300;
    auto X = random_markers(g, n, 31, 3.01 * g.h);
    t.prepare(X, std::vector<Kernel>(n, kernel));
    auto lin = [](int d, const Vec& x) { return 1.0 + d + 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2]; };
    const FaceField u = face_field(
        g, [&](int d, int i, int j, int k) { return lin(d, g.face_position(d, i, j, k)); });
    std::vector<Vec> U;
    t.interpolate(u, U);
    double e = 0;
    for (size_t k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d) e = std::max(e, std::fabs(U[k][d] - lin(d, X[k])));
    EXPECT_LT(e, 1e-12);
  }
}

// IB_4 markers give the same values through both paths: the unrolled blocks of a set of IB_4
// markers only (interpolate_range_ib4) and the per-component blocks they take next to one
// IB_5 marker (interpolate_range); both sum in tensor order, so to the bit. Near the walls
// (folded stencils) included.
TEST(Interpolate, AllIB4MarkersTakeTheSameValuesAsMixedOnes) {
  const MacGrid g = make_grid({false, false, false});
  const FaceField u = random_field(g, 41);
  const size_t n = 600;
  auto X = random_markers(g, n, 43);
  SpreadInterpolate all4(g, make_rules(g, 2));
  all4.prepare(X, std::vector<Kernel>(n, Kernel::kIB4));
  std::vector<Vec> U4;
  all4.interpolate(u, U4);
  auto Xm = X;
  Xm.push_back(X[0]);
  std::vector<Kernel> km(n, Kernel::kIB4);
  km.push_back(Kernel::kIB5);
  SpreadInterpolate mixed(g, make_rules(g, 2));
  mixed.prepare(Xm, km);
  std::vector<Vec> Um;
  mixed.interpolate(u, Um);
  size_t differ = 0;
  for (size_t k = 0; k < n; ++k)
    if (U4[k] != Um[k]) ++differ;
  EXPECT_EQ(differ, 0u);
  double norm = 0.0;
  for (size_t k = 0; k < n; ++k) norm += U4[k].squaredNorm();
  EXPECT_GT(norm, 0.0);
}

// IB_5 markers whose x rows have 8 faces from the stencil's first take 8-wide vector rows,
// the others 4 + 1: the same values to the bit. The same markers and face values on a box 3
// cells longer in x put the markers near the upper x end of the short box on the wide path.
TEST(Interpolate, WideRowsGiveTheSameValuesAsNarrowOnes) {
  MacGrid g_short = make_grid({false, false, false});
  MacGrid g_long = g_short;
  g_long.n[0] += 3;
  const size_t n = 400;
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> ux(g_short.hi()[0] - 6.0 * g_short.h,
                                            g_short.hi()[0] - 3.0 * g_short.h);
  auto X = random_markers(g_short, n, 49, 3.01 * g_short.h);
  for (auto& x : X) x[0] = ux(rng);  // stencils inside, rows shorter than 8 faces
  auto value = [](int d, int i, int j, int k) {
    return std::sin(0.7 * i + 1.3 * j + 0.4 * k + 2.1 * d);
  };
  auto field = [&](const MacGrid& g) { return face_field(g, value); };
  std::vector<Vec> Us, Ul;
  SpreadInterpolate ts(g_short, make_rules(g_short, -1)), tl(g_long, make_rules(g_long, -1));
  ts.prepare(X, std::vector<Kernel>(n, Kernel::kIB5));
  tl.prepare(X, std::vector<Kernel>(n, Kernel::kIB5));
  ts.interpolate(field(g_short), Us);
  tl.interpolate(field(g_long), Ul);
  size_t differ = 0;
  for (size_t k = 0; k < n; ++k) differ += Us[k] != Ul[k];
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(Us[0].norm(), 0.0);
}

// The folding itself (not only its adjointness): fields that obey the ghost rules and are
// linear along each axis are interpolated exactly right next to the walls and in corners.
//   odd, normal component (boundary DOF):  u_ghost = 2 u_0 - u_mirror: any linear profile;
//   odd, tangential component:             u_ghost = -u_mirror: linear profiles vanishing on the
//   wall; even (traction, normal component):     u_ghost = u_mirror: profiles constant along the
//   axis.
TEST(Interpolate, GhostRulesAreExactForCompatibleFieldsAtWallsAndCorners) {
  const MacGrid g = make_grid({false, false, false});
  const GhostRules rules = make_rules(g, 1);  // y faces traction, x and z walls
  SpreadInterpolate t(g, rules);
  const auto hi = g.hi();
  for (int corner = 0; corner < 2; ++corner) {
    auto factor = [&](int d, int e, double x) {
      const GhostRule r = rules[d][e][corner];
      const double dist = corner == 0 ? x - g.lo[e] : hi[e] - x;  // distance to the wall
      if (r == GhostRule::kEven) return 1.0;
      if (e == d) return 0.7 + 2.0 * dist;
      return dist;
    };
    auto field = [&](int d, const Vec& x) {
      return factor(d, 0, x[0]) * factor(d, 1, x[1]) * factor(d, 2, x[2]);
    };
    const FaceField u = face_field(
        g, [&](int d, int i, int j, int k) { return field(d, g.face_position(d, i, j, k)); });
    // markers within 2.9 h of the corner's three walls (far from the opposite walls)
    std::mt19937_64 rng(100 + corner);
    std::uniform_real_distribution<double> ud(0.0, 2.9 * g.h);
    std::vector<Vec> X(400);
    for (auto& x : X)
      for (int e = 0; e < 3; ++e) x[e] = corner == 0 ? g.lo[e] + ud(rng) : hi[e] - ud(rng);
    X[0] = corner == 0 ? Vec(g.lo[0], g.lo[1], g.lo[2]) : Vec(hi[0], hi[1], hi[2]);
    for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
      t.prepare(X, std::vector<Kernel>(X.size(), kernel));
      std::vector<Vec> U;
      t.interpolate(u, U);
      double e = 0;
      for (size_t k = 0; k < X.size(); ++k)
        for (int d = 0; d < 3; ++d) e = std::max(e, std::fabs(U[k][d] - field(d, X[k])));
      EXPECT_LT(e, 1e-13) << kernel_name(kernel) << " corner " << corner;
    }
  }
}

// Periodic y, and every axis bounded (prepare()'s branch-free tile pass, which must put each
// marker in its own slab for the two-colour spread).
TEST(Transfer, BitIdenticalAcrossRunsAndThreadCounts) {
  for (const auto periodic :
       {std::array<bool, 3>{false, true, false}, std::array<bool, 3>{false, false, false}}) {
    const MacGrid g = make_grid(periodic);
    SpreadInterpolate t(g, make_rules(g, 2));
    ASSERT_GE(t.n_slabs(), 4);
    const size_t n = 20000;
    auto X = random_markers(g, n, 41);
    t.prepare(X, std::vector<Kernel>(n, Kernel::kIB5));
    const auto F = random_vectors(n, 43);
    const FaceField u = random_field(g, 47);
    auto run = [&](int threads, FaceField& f, std::vector<Vec>& U) {
      omp_set_num_threads(threads);
      f.resize(g);
      t.prepare(X, std::vector<Kernel>(n, Kernel::kIB5));
      t.spread(F, f);
      t.interpolate(u, U);
    };
    FaceField f1, f2, f2b, f3;
    std::vector<Vec> U1, U2, U2b, U3;
    run(1, f1, U1);
    run(2, f2, U2);
    run(2, f2b, U2b);
    // prepared on one thread, used on three (the per-thread stencil buffers grow on use)
    omp_set_num_threads(1);
    t.prepare(X, std::vector<Kernel>(n, Kernel::kIB5));
    omp_set_num_threads(3);
    f3.resize(g);
    t.spread(F, f3);
    t.interpolate(u, U3);
    EXPECT_EQ(f1.c, f3.c);
    for (size_t k = 0; k < n; ++k) ASSERT_EQ(U1[k], U3[k]);
    omp_set_num_threads(2);
    double max_diff = 0.0;
    for (int d = 0; d < 3; ++d)
      for (size_t i = 0; i < f1.c[d].size(); ++i)
        max_diff = std::max(max_diff, std::fabs(f1.c[d][i] - f2.c[d][i]));
    std::printf("spread 1 vs 2 threads: max |difference| = %.3e\n", max_diff);
    // The slab colouring fixes the summation order: identical for any thread count, and a fortiori
    // for two runs with the same count.
    EXPECT_EQ(f2.c, f2b.c);
    EXPECT_EQ(f1.c, f2.c);
    for (size_t k = 0; k < n; ++k) {
      ASSERT_EQ(U2[k], U2b[k]);
      ASSERT_EQ(U1[k], U2[k]);
    }
  }
}

// clear_last_spread() zeroes everything a spread wrote: markers clustered in a few slabs (some
// on the lower and upper z faces, where weight folds back), bounded and periodic z, two
// spreads accumulated before one clear; the planes far from the markers are never touched.
TEST(Transfer, ClearLastSpreadZeroesAllItWrote) {
  for (const bool periodic_z : {false, true}) {
    const MacGrid g = make_grid({false, true, periodic_z});
    SpreadInterpolate t(g, make_rules(g, 0));
    ASSERT_GE(t.n_slabs(), 4);
    const auto hi = g.hi();
    for (const double z_frac : {0.0, 0.5, 1.0}) {
      std::vector<Vec> X = random_markers(g, 300, 7);
      for (size_t k = 0; k < X.size(); ++k) {
        // a band two cells thick at z_frac of the height (on the face itself for 0 and 1)
        const double z =
            g.lo[2] + z_frac * (hi[2] - g.lo[2]) + (z_frac == 1.0 ? -1.0 : 1.0) * (k % 3) * g.h;
        X[k][2] = std::clamp(z, g.lo[2], hi[2]);
      }
      const std::vector<Kernel> kern(X.size(), Kernel::kIB5);
      FaceField f;
      f.resize(g);
      t.prepare(X, kern);
      t.spread(random_vectors(X.size(), 3), f);
      for (auto& x : X) x[2] = std::clamp(x[2] + 0.5 * g.h, g.lo[2], hi[2]);
      t.prepare(X, kern);
      t.spread(random_vectors(X.size(), 5), f);
      double written = 0.0;
      for (int d = 0; d < 3; ++d)
        for (double v : f.c[d]) written = std::max(written, std::fabs(v));
      ASSERT_GT(written, 0.0);
      t.clear_last_spread(f);
      for (int d = 0; d < 3; ++d)
        for (size_t i = 0; i < f.c[d].size(); ++i)
          ASSERT_EQ(f.c[d][i], 0.0) << "component " << d << " index " << i << " z_frac " << z_frac
                                    << " periodic " << periodic_z;
      // Nothing left to clear: a second call is a no-op on a field that is not zero.
      FaceField ones;
      ones.resize(g);
      for (auto& a : ones.c) std::fill(a.begin(), a.end(), 1.0);
      t.clear_last_spread(ones);
      for (int d = 0; d < 3; ++d) EXPECT_EQ(ones.c[d][0], 1.0);
    }
  }
}

// J (a u + b v), formed on the planes the markers reach, equals a J u + b J v: markers on
// faces and corners (folding), bounded and periodic z, and a second call after the markers
// moved to other planes (the workspace's stale planes must not leak in).
TEST(Transfer, InterpolatedCombinationEqualsCombinedInterpolations) {
  for (const bool periodic_z : {false, true}) {
    const MacGrid g = make_grid({false, true, periodic_z});
    SpreadInterpolate t(g, make_rules(g, 2));
    const auto hi = g.hi();
    for (const int band : {0, 1, 2}) {
      const FaceField u = random_field(g, 21 + band),
                      v = random_field(g, 31 + band);  // new fields each call
      // band 1: the lowest and highest cells of slab 2 only (z cells 10 and 14), so the
      // stencils reach 2-3 planes into the empty neighbouring slabs; 0 and 2: on the z faces.
      std::vector<Vec> X = random_markers(g, 400, 9);
      for (size_t k = 0; k < X.size(); ++k) {
        const double z =
            band == 1 ? g.lo[2] + ((k % 2) ? 14.9 : 10.05) * g.h
                      : (band == 0 ? g.lo[2] + (k % 3) * 0.4 * g.h : hi[2] - (k % 3) * 0.4 * g.h);
        X[k][2] = std::clamp(z, g.lo[2], hi[2]);
      }
      const double z_frac = band;
      t.prepare(X, std::vector<Kernel>(X.size(), Kernel::kIB5));
      std::vector<Vec> Uc, Uu, Uv;
      t.interpolate_combination(0.3, u, 0.7, v, Uc);
      t.interpolate(u, Uu);
      t.interpolate(v, Uv);
      double err = 0.0, scale = 0.0;
      for (size_t k = 0; k < X.size(); ++k) {
        err = std::max(err, (Uc[k] - (0.3 * Uu[k] + 0.7 * Uv[k])).cwiseAbs().maxCoeff());
        scale = std::max(scale, Uu[k].cwiseAbs().maxCoeff());
      }
      EXPECT_LT(err, 1e-14 * std::max(1.0, scale))
          << "z_frac " << z_frac << " periodic " << periodic_z;
    }
  }
}

// Markers in a small cluster (the valve in its box): the combination is formed, and the spread
// cleared, only in the box of faces the cluster's stencils reach. Clusters on a bounded x or y
// face (folding), at corners, in the middle and on a periodic y axis, one after the other (the
// workspace's values from the last cluster must not leak in); spreads of several clusters
// before one clear (the union is cleared).
TEST(Transfer, ClusteredMarkersReachOnlyTheirBox) {
  for (const bool periodic_y : {false, true}) {
    const MacGrid g = make_grid({false, periodic_y, false});
    SpreadInterpolate t(g, make_rules(g, 0));
    const auto hi = g.hi();
    FaceField f;
    f.resize(g);
    // cluster centres as fractions of the box; 0 and 1: on a face
    const double centres[][3] = {
        {0.0, 0.5, 0.5}, {1.0, 1.0, 0.3}, {0.5, 0.0, 0.7}, {0.45, 0.55, 0.5}};
    int cluster = 0;
    for (const auto& c : centres) {
      std::vector<Vec> X = random_markers(g, 200, 60 + unsigned(cluster), 0.0);
      for (size_t k = 0; k < X.size(); ++k)
        for (int e = 0; e < 3; ++e) {
          const double centre = g.lo[e] + c[e] * (hi[e] - g.lo[e]);
          const double offset =
              (k % 5 == size_t(e)) ? 0.0 : 1.5 * g.h * std::sin(double(7 * k + e));
          X[k][e] = std::clamp(centre + offset, g.lo[e], hi[e]);
        }
      const std::vector<Kernel> kern(X.size(), cluster % 2 ? Kernel::kIB4 : Kernel::kIB5);
      t.prepare(X, kern);
      const FaceField u = random_field(g, 70 + unsigned(cluster)),
                      v = random_field(g, 80 + unsigned(cluster));
      std::vector<Vec> Uc, Uu, Uv;
      t.interpolate_combination(0.3, u, 0.7, v, Uc);
      t.interpolate(u, Uu);
      t.interpolate(v, Uv);
      double err = 0.0;
      for (size_t k = 0; k < X.size(); ++k)
        err = std::max(err, (Uc[k] - (0.3 * Uu[k] + 0.7 * Uv[k])).cwiseAbs().maxCoeff());
      EXPECT_LT(err, 1e-14) << "cluster " << cluster << " periodic y " << periodic_y;
      t.spread(random_vectors(X.size(), 90 + unsigned(cluster)), f);
      if (cluster % 2 == 1) {  // two clusters spread, then one clear
        double written = 0.0;
        for (int d = 0; d < 3; ++d)
          for (double w : f.c[d]) written = std::max(written, std::fabs(w));
        ASSERT_GT(written, 0.0);
        t.clear_last_spread(f);
        for (int d = 0; d < 3; ++d)
          for (size_t i = 0; i < f.c[d].size(); ++i)
            ASSERT_EQ(f.c[d][i], 0.0) << "component " << d << " index " << i << " cluster "
                                      << cluster << " periodic y " << periodic_y;
      }
      ++cluster;
    }
  }
}

// interpolate_at(): U = J(X1) u with X1's stencils made per block, bit for bit what a sorted
// prepare(X1) gives, for both kernels (more than one block, several walls); the stored
// stencils stay those of X0 (interpolate() and spread() still act at X0). n = 3005: the last
// 5 markers of the last block (blocks of 256, batches of 8) get their stencils one at a time,
// in X0's order; in X1's sorted order other markers do, and all must come out as in a batch.
TEST(Transfer, InterpolateAtGivesTheSortedValuesAndKeepsThePreparedStencils) {
  for (Kernel kernel : {Kernel::kIB4, Kernel::kIB5}) {
    SCOPED_TRACE(kernel_name(kernel));
    const MacGrid g = make_grid({false, true, false});
    const size_t n = 3005;
    const auto X0 = random_markers(g, n, 61);
    std::vector<Vec> X1 = X0;
    const auto hi = g.hi();
    for (size_t k = 0; k < n; ++k)
      for (int e = 0; e < 3; ++e)
        X1[k][e] = std::clamp(X0[k][e] + 0.7 * g.h * std::cos(double(k + 2 * e)), g.lo[e], hi[e]);
    const std::vector<Kernel> kern(n, kernel);
    const FaceField u = random_field(g, 63);
    SpreadInterpolate t(g, make_rules(g, 2)), ref(g, make_rules(g, 2));
    std::vector<Vec> Uat, U1, U0, U0ref;
    t.prepare(X0, kern);
    t.interpolate_at(X1, kern, u, Uat);
    ref.prepare(X1, kern);
    ref.interpolate(u, U1);
    for (size_t k = 0; k < n; ++k) ASSERT_EQ(Uat[k], U1[k]) << k;
    t.interpolate(u, U0);  // still at X0
    ref.prepare(X0, kern);
    ref.interpolate(u, U0ref);
    for (size_t k = 0; k < n; ++k) ASSERT_EQ(U0[k], U0ref[k]) << k;
    FaceField f, fref;
    f.resize(g), fref.resize(g);
    const auto F = random_vectors(n, 65);
    t.spread(F, f);
    ref.spread(F, fref);
    for (int d = 0; d < 3; ++d) ASSERT_EQ(f.c[d], fref.c[d]);
    std::vector<Vec> Xbad = X1;
    Xbad[17][0] = hi[0] + g.h;
    Xbad[2000][2] = std::nan("");
    try {
      t.interpolate_at(Xbad, kern, u, Uat);
      ADD_FAILURE() << "no exception";
    } catch (const std::out_of_range& e) {
      EXPECT_NE(std::string(e.what()).find("marker 17 "), std::string::npos) << e.what();
    }
  }
}

TEST(Transfer, RejectsMarkersOutsideTheBox) {
  const MacGrid g = make_grid({false, false, true});
  SpreadInterpolate t(g, make_rules(g, -1));
  std::vector<Vec> X = {Vec(0.0, 0.4, 1.5), Vec(0.0, 0.2 - 1e-9, 1.5)};
  EXPECT_THROW(t.prepare(X, std::vector<Kernel>(2, Kernel::kIB4)), std::out_of_range);
  X[1][1] = 0.3;
  X[1][2] = 100.0;  // periodic axis: allowed
  EXPECT_NO_THROW(t.prepare(X, std::vector<Kernel>(2, Kernel::kIB4)));
  X[0][0] = std::nan("");
  EXPECT_THROW(t.prepare(X, std::vector<Kernel>(2, Kernel::kIB4)), std::out_of_range);
}

// A box bounded on every axis takes prepare()'s branch-free tile pass: the markers on the
// faces are accepted, and the first marker outside (each side, NaN, infinity) is the one the
// error names.
TEST(Transfer, BoundedBoxAcceptsItsFacesAndNamesTheFirstMarkerOutside) {
  const MacGrid g = make_grid({false, false, false});
  SpreadInterpolate t(g, make_rules(g, -1));
  const auto hi = g.hi();
  const Vec lo(g.lo[0], g.lo[1], g.lo[2]), top(hi[0], hi[1], hi[2]);
  const Vec mid = 0.5 * (lo + top);
  std::vector<Vec> X = {mid, lo, top, mid, mid};
  const std::vector<Kernel> k(X.size(), Kernel::kIB5);
  EXPECT_NO_THROW(t.prepare(X, k));
  FaceField u;  // the markers on the faces read only faces of the grid
  u.resize(g);
  std::vector<Vec> U;
  EXPECT_NO_THROW(t.interpolate(u, U));
  ASSERT_EQ(U.size(), X.size());
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e)
    for (double bad : {lo[e] - 1e-9, top[e] + 1e-9, nan, inf, -inf}) {
      std::vector<Vec> Y = X;
      Y[3][e] = bad;
      Y[4][e] = bad;  // a second one after it: the first is named
      try {
        t.prepare(Y, k);
        ADD_FAILURE() << "axis " << e << " value " << bad << " accepted";
      } catch (const std::out_of_range& ex) {
        EXPECT_NE(std::string(ex.what()).find("marker 3 "), std::string::npos) << ex.what();
      }
    }
  EXPECT_NO_THROW(t.prepare(X, k));  // and usable again
}

TEST(Transfer, RejectsInconsistentRules) {
  MacGrid g = make_grid({true, false, false});
  GhostRules r = make_rules(g, -1);
  r[1][0][0] = GhostRule::kOdd;  // periodic axis with a wall rule
  EXPECT_THROW(SpreadInterpolate(g, r), std::invalid_argument);
  g.n[1] = 3;
  EXPECT_THROW(SpreadInterpolate(g, make_rules(g, -1)), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi::ib
