// The type-IV transform built from half-length complex FFTs equals FFTW's REDFT11 / RODFT11
// 3-D r2r transform for every combination of kinds, several even sizes, 1 and 2 threads, and
// is bit-identical for any thread count.
#include "fsirun/fluid/type4_transform.h"

#include <fftw3.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

namespace hv::fsi {
namespace {

std::vector<double> fftw_reference(std::array<int, 3> n, std::array<bool, 3> sine,
                                   const std::vector<double>& x) {
  std::vector<double> y = x;
  auto kind = [&](int a) { return sine[a] ? FFTW_RODFT11 : FFTW_REDFT11; };
  fftw_plan p = fftw_plan_r2r_3d(n[2], n[1], n[0], y.data(), y.data(), kind(2), kind(1), kind(0),
                                 FFTW_ESTIMATE);
  fftw_execute(p);
  fftw_destroy_plan(p);
  return y;
}

TEST(Type4Transform, EqualsFftwR2rForEveryKindAndSize) {
  std::mt19937_64 gen(13);
  std::uniform_real_distribution<double> dist(-1, 1);
  for (const std::array<int, 3> n :
       {std::array<int, 3>{8, 6, 10}, {16, 4, 12}, {2, 2, 2}, {96, 48, 128}}) {
    const size_t total = size_t(n[0]) * n[1] * n[2];
    std::vector<double> x(total);
    for (auto& v : x) v = dist(gen);
    for (int combo = 0; combo < 8; ++combo) {
      const std::array<bool, 3> sine{bool(combo & 1), bool(combo & 2), bool(combo & 4)};
      const std::vector<double> ref = fftw_reference(n, sine, x);
      double rmax = 0.0;
      for (double v : ref) rmax = std::max(rmax, std::abs(v));
      std::vector<double> first;
      for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Type4Transform3D t(n, sine, false);
        std::vector<double> y = x;
        t.execute(y.data());
        double err = 0.0;
        for (size_t i = 0; i < total; ++i) err = std::max(err, std::abs(y[i] - ref[i]));
        EXPECT_LT(err / rmax, 1e-14) << n[0] << "x" << n[1] << "x" << n[2] << " kinds " << combo;
        if (threads == 1)
          first = y;
        else
          EXPECT_EQ(y, first) << "thread count changed the result";
        if (combo == 7 && threads == 1 && n[0] == 96)
          std::cout << "96x48x128 sine-sine-sine vs FFTW RODFT11: max |diff| / max |y| = "
                    << err / rmax << "\n";
      }
    }
  }
  omp_set_num_threads(2);
}

// Applied twice it is 8 n_x n_y n_z times the identity (each 1-D kind is self-inverse up to 2n).
TEST(Type4Transform, IsItsOwnInverseUpToScale) {
  const std::array<int, 3> n{12, 10, 8};
  const size_t total = size_t(n[0]) * n[1] * n[2];
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> dist(-1, 1);
  std::vector<double> x(total);
  for (auto& v : x) v = dist(gen);
  Type4Transform3D t(n, {true, false, true}, false);
  std::vector<double> y = x;
  t.execute(y.data());
  t.execute(y.data());
  const double scale = 8.0 * n[0] * n[1] * n[2];
  double err = 0.0;
  for (size_t i = 0; i < total; ++i) err = std::max(err, std::abs(y[i] / scale - x[i]));
  EXPECT_LT(err, 1e-14);
}

// Out of place: the same numbers, the input untouched.
TEST(Type4Transform, OutOfPlaceEqualsInPlace) {
  const std::array<int, 3> n{10, 6, 8};
  const size_t total = size_t(n[0]) * n[1] * n[2];
  std::mt19937_64 gen(19);
  std::uniform_real_distribution<double> dist(-1, 1);
  std::vector<double> x(total);
  for (auto& v : x) v = dist(gen);
  Type4Transform3D t(n, {false, true, true}, false);
  const std::vector<double> x0 = x;
  std::vector<double> y(total, 7.0), z = x;
  t.execute(x.data(), y.data());
  t.execute(z.data());
  EXPECT_EQ(x, x0);
  EXPECT_EQ(y, z);
}

// The AVX2 path (x-row twiddles as 4-wide vectors: blocks of 4 plus a scalar tail) gives
// the scalar path's numbers bit for bit, for x lengths with and without a tail.
TEST(Type4Transform, VectorPathEqualsScalarPath) {
  if (!Type4Transform3D::vector_path())
    GTEST_SKIP() << "no AVX2 on this CPU: only the scalar path runs";
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> dist(-1, 1);
  omp_set_num_threads(1);
  for (const std::array<int, 3> n :
       {std::array<int, 3>{96, 48, 16}, {20, 6, 4}, {14, 4, 6}, {2, 2, 2}}) {
    std::vector<double> x(size_t(n[0]) * n[1] * n[2]);
    for (auto& v : x) v = dist(gen);
    for (int combo = 0; combo < 8; ++combo) {
      const std::array<bool, 3> sine{bool(combo & 1), bool(combo & 2), bool(combo & 4)};
      Type4Transform3D t(n, sine, false);
      std::vector<double> yv = x, ys = x;
      t.execute(yv.data());
      Type4Transform3D::set_vector_path_for_tests(false);
      t.execute(ys.data());
      Type4Transform3D::set_vector_path_for_tests(true);
      EXPECT_EQ(yv, ys) << n[0] << "x" << n[1] << "x" << n[2] << " kinds " << combo;
    }
  }
  omp_set_num_threads(2);
}

TEST(Type4Transform, RejectsOddLengths) {
  EXPECT_FALSE(Type4Transform3D::supported({8, 7, 4}));
  EXPECT_FALSE(Type4Transform3D::supported({8, 4, 1}));
  EXPECT_TRUE(Type4Transform3D::supported({8, 4, 2}));
  EXPECT_THROW(Type4Transform3D({9, 4, 4}, {false, false, false}, false), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi
