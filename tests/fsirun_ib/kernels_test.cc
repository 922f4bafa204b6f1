// Kernel moment conditions and point values (validation.md "Kernel moments", fsi-spec.md §4.5).
#include "fsirun/ib/kernels.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hv::fsi::ib {
namespace {

// Sum over the integer points j of g(s - j) phi(s - j) for a kernel of support < 3.
template <class G>
double moment(Kernel k, double s, G g) {
  double sum = 0.0;
  for (int j = int(std::floor(s)) - 4; j <= int(std::floor(s)) + 4; ++j)
    sum += g(s - j) * phi(k, s - j);
  return sum;
}

constexpr int kShifts = 1001;

TEST(Kernels, PartitionOfUnityAndZeroFirstMoment) {
  for (Kernel k : {Kernel::kIB4, Kernel::kIB5}) {
    double e0 = 0, e1 = 0;
    for (int t = 0; t < kShifts; ++t) {
      const double s = -3.0 + 7.0 * t / (kShifts - 1);  // shifts across several cells
      e0 = std::max(e0, std::fabs(moment(k, s, [](double) { return 1.0; }) - 1.0));
      e1 = std::max(e1, std::fabs(moment(k, s, [](double r) { return r; })));
    }
    EXPECT_LT(e0, 2e-15) << kernel_name(k);
    EXPECT_LT(e1, 2e-15) << kernel_name(k);
    RecordProperty(kernel_name(k) + "_max_err_sum_phi", std::to_string(e0));
    RecordProperty(kernel_name(k) + "_max_err_first_moment", std::to_string(e1));
    std::printf("%s: max |sum phi - 1| = %.2e, max |sum r phi| = %.2e over %d shifts\n",
                kernel_name(k).c_str(), e0, e1, kShifts);
  }
}

TEST(Kernels, IB4SumOfSquaresIsThreeEighths) {
  double e = 0;
  for (int t = 0; t < kShifts; ++t) {
    const double s = -2.0 + 5.0 * t / (kShifts - 1);
    double sum = 0.0;
    for (int j = -8; j <= 8; ++j) sum += std::pow(phi_ib4(s - j), 2);
    e = std::max(e, std::fabs(sum - 3.0 / 8.0));
    // even and odd sums are each 1/2 (the IB_4 defining condition)
    double even = 0.0;
    for (int j = -8; j <= 8; j += 2) even += phi_ib4(s - j);
    EXPECT_NEAR(even, 0.5, 1e-15);
  }
  EXPECT_LT(e, 1e-15);
  std::printf("IB_4: max |sum phi^2 - 3/8| = %.2e\n", e);
}

TEST(Kernels, IB5SecondMomentIsConstantK) {
  const double K = ib5_second_moment();
  EXPECT_NEAR(K, 0.494890, 5e-7);  // as quoted in fsi-spec.md
  EXPECT_NEAR(K, (38.0 - std::sqrt(69.0)) / 60.0, 1e-16);
  // the folded radicand coefficients of the inline psi
  EXPECT_NEAR(detail::kD0, 3123.0 - 6840.0 * K + 3600.0 * K * K, 1e-12);
  EXPECT_NEAR(detail::kD2, -12440.0 + 25680.0 * K - 12600.0 * K * K, 1e-12);
  EXPECT_NEAR(detail::kD4, 8080.0 - 8400.0 * K, 1e-12);
  double e = 0;
  for (int t = 0; t < kShifts; ++t) {
    const double s = -2.0 + 5.0 * t / (kShifts - 1);
    e = std::max(e, std::fabs(moment(Kernel::kIB5, s, [](double r) { return r * r; }) - K));
  }
  EXPECT_LT(e, 2e-15);
  std::printf("IB_5: K = %.9f, max |sum r^2 phi - K| = %.2e\n", K, e);
}

TEST(Kernels, IB5PointValues) {
  EXPECT_NEAR(phi_ib5(0.0), 0.540743, 5e-7);
  EXPECT_NEAR(phi_ib5(1.0), 0.223689, 5e-7);
  EXPECT_NEAR(phi_ib5(-1.0), 0.223689, 5e-7);
  EXPECT_NEAR(phi_ib5(2.0), 0.005939, 5e-7);
  EXPECT_EQ(phi_ib5(2.5000001), 0.0);
  EXPECT_EQ(phi_ib4(2.0000001), 0.0);
  // IB_4 at the centre: (3 + 1)/8
  EXPECT_DOUBLE_EQ(phi_ib4(0.0), 0.5);
}

TEST(Kernels, ContinuousAtBreakPoints) {
  const double eps = 1e-9;
  for (double b : {1.0, 2.0}) {
    EXPECT_NEAR(phi_ib4(b - eps), phi_ib4(b + eps), 1e-8) << "IB_4 at " << b;
  }
  for (double b : {0.5, 1.5, 2.5}) {
    EXPECT_NEAR(phi_ib5(b - eps), phi_ib5(b + eps), 1e-8) << "IB_5 at " << b;
  }
  EXPECT_NEAR(phi_ib4(2.0), 0.0, 1e-15);
  EXPECT_NEAR(phi_ib5(2.5), 0.0, 1e-12);
}

TEST(Kernels, StencilWeightsMatchPointValues) {
  for (Kernel k : {Kernel::kIB4, Kernel::kIB5}) {
    double e = 0;
    for (int t = 0; t < kShifts; ++t) {
      const double s = -3.0 + 9.0 * t / (kShifts - 1);
      Stencil1D st;
      stencil_weights(k, s, st);
      ASSERT_EQ(st.width, stencil_width(k));
      double sum = 0.0;
      for (int q = 0; q < st.width; ++q) {
        e = std::max(e, std::fabs(st.w[q] - phi(k, s - (st.first + q))));
        sum += st.w[q];
      }
      EXPECT_NEAR(sum, 1.0, 2e-15);
      // no weight outside the stencil (a point exactly at the support edge has phi = 0 up to
      // round-off)
      EXPECT_NEAR(phi(k, s - (st.first - 1)), 0.0, 1e-15);
      EXPECT_NEAR(phi(k, s - (st.first + st.width)), 0.0, 1e-15);
    }
    EXPECT_LT(e, 1e-15) << kernel_name(k);
  }
}

// The batched IB_5 stencils (prepare's hot path) equal the one-at-a-time ones bit for bit
// (prepare() computes a marker's stencils in a batch or alone, by its place in the order).
TEST(Kernels, BatchedIB5StencilsMatchSingle) {
  double e = 0;
  for (int t = 0; t < kShifts; t += kBatch) {
    double s[kBatch];
    for (int i = 0; i < kBatch; ++i) s[i] = -3.0 + 9.0 * (t + i) / (kShifts - 1);
    Stencil1D out[kBatch];
    stencil_weights_ib5_batch(s, out);
    for (int i = 0; i < kBatch; ++i) {
      Stencil1D one;
      stencil_weights(Kernel::kIB5, s[i], one);
      ASSERT_EQ(out[i].first, one.first) << s[i];
      ASSERT_EQ(out[i].width, 5);
      for (int q = 0; q < 5; ++q) e = std::max(e, std::fabs(out[i].w[q] - one.w[q]));
    }
  }
  EXPECT_EQ(e, 0.0);
}

TEST(Kernels, Names) {
  EXPECT_EQ(kernel_from_name("IB_4"), Kernel::kIB4);
  EXPECT_EQ(kernel_from_name("IB_5"), Kernel::kIB5);
  EXPECT_THROW(kernel_from_name("BSPLINE_3"), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi::ib
