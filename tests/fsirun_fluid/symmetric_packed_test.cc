// SymmetricPacked (the capacitance solve's C^{-1}): y = A x from the packed lower triangle
// equals the dense product to round-off, for sizes around the four-lane blocks, and the AVX2
// and scalar paths give the same bits.
#include "fsirun/fluid/symmetric_packed.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace hv::fsi {
namespace {

Eigen::MatrixXd random_symmetric(int n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> dist(-1, 1);
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) a(i, j) = a(j, i) = dist(gen);
  return a;
}

TEST(SymmetricPacked, EqualsDenseProduct) {
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 31, 100, 257}) {
    const Eigen::MatrixXd a = random_symmetric(n, 3 + unsigned(n));
    Eigen::MatrixXd lower_only = a;  // the upper triangle must not be read
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) lower_only(i, j) = 1e300;
    const SymmetricPacked p(lower_only);
    EXPECT_EQ(p.size(), size_t(n));
    std::mt19937_64 gen(99);
    std::uniform_real_distribution<double> dist(-1, 1);
    Eigen::VectorXd x(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = dist(gen);
    p.multiply(x.data(), y.data());
    const Eigen::VectorXd ref = a * x;
    EXPECT_LE((y - ref).cwiseAbs().maxCoeff(), 1e-14 * n) << "n = " << n;
  }
}

TEST(SymmetricPacked, VectorPathEqualsScalarPath) {
  for (int n : {1, 5, 8, 13, 64, 301}) {
    const SymmetricPacked p(random_symmetric(n, 17 + unsigned(n)));
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -2.0, 3.0), yv(n), ys(n);
    SymmetricPacked::set_vector_path_for_tests(true);
    p.multiply(x.data(), yv.data());
    SymmetricPacked::set_vector_path_for_tests(false);
    p.multiply(x.data(), ys.data());
    SymmetricPacked::set_vector_path_for_tests(true);
    EXPECT_EQ(std::memcmp(yv.data(), ys.data(), sizeof(double) * size_t(n)), 0) << "n = " << n;
  }
}

TEST(SymmetricPacked, LaneDotIsADotProductWithTheSameBitsOnBothPaths) {
  for (size_t n : {size_t(0), size_t(1), size_t(3), size_t(4), size_t(6), size_t(96), size_t(97),
                   size_t(1001)}) {
    std::vector<double> a(n), x(n);
    double ref = 0.0;
    for (size_t i = 0; i < n; ++i) {
      a[i] = std::cos(0.7 * double(i)), x[i] = 1.0 / (1.0 + double(i));
      ref += a[i] * x[i];
    }
    SymmetricPacked::set_vector_path_for_tests(true);
    const double v = lane_dot(a.data(), x.data(), n);
    SymmetricPacked::set_vector_path_for_tests(false);
    const double s = lane_dot(a.data(), x.data(), n);
    SymmetricPacked::set_vector_path_for_tests(true);
    EXPECT_EQ(std::memcmp(&v, &s, sizeof v), 0) << n;
    EXPECT_NEAR(v, ref, 1e-14 * (1.0 + std::abs(ref))) << n;
  }
}

TEST(SymmetricPacked, RefusesANonSquareMatrix) {
  EXPECT_THROW(SymmetricPacked(Eigen::MatrixXd(3, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi
