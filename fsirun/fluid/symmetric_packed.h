// A dense symmetric matrix kept as its lower triangle, packed row by row (row i: A(i, 0..i)),
// and y = A x in one pass over it: each stored value is read once and used twice (the dot
// product of row i and the axpy of column i). Half the memory traffic of a full product or
// of the two triangular solves with a Cholesky factor, which is what bounds the per-step
// capacitance solve (fsirun/fluid/pressure_solver.h): 1,436 opening cells on the coarse grid, an
// 8 MB triangle.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace hv::fsi {

class SymmetricPacked {
 public:
  SymmetricPacked() = default;
  // The lower triangle of a (a must be square; its upper triangle is not read).
  explicit SymmetricPacked(const Eigen::MatrixXd& a);
  size_t size() const { return n_; }
  // y = A x (y must not alias x). Four lanes with AVX2 where the CPU has it; both paths add
  // in the same order, so they give the same numbers.
  void multiply(const double* x, double* y) const;
  // Tests: force the scalar path (false) or the CPU's best (true).
  static void set_vector_path_for_tests(bool on);

 private:
  size_t n_ = 0;
  std::vector<double> p_;  // n (n + 1) / 2 values
};

// sum_j a[j] x[j] in four lanes l = j mod 4 (lane l's terms in increasing j), summed as
// (l0 + l1) + (l2 + l3): AVX2 where the CPU has it, else scalar, the same bits either way (the
// lanes SymmetricPacked::multiply uses for its row products).
double lane_dot(const double* a, const double* x, size_t n);

}  // namespace hv::fsi
