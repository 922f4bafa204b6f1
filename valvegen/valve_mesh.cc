#include "valvegen/valve_mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hv::valvegen {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

ValveMesh::ValveMesh(int N, int n_leaflets, const Skeleton& skel)
    : N_(N), n_leaflets_(n_leaflets), skel_(skel) {
  if (N <= 0 || N % 12 != 0)
    throw std::invalid_argument("N must be a positive multiple of 12, got " + std::to_string(N));
  if (n_leaflets < 2 || N % n_leaflets != 0 || (N / n_leaflets) % 2 != 0)
    throw std::invalid_argument("N / n_leaflets must be an even integer");
  n_each_ = N / n_leaflets;
  j_max_ = N;
  k_max_ = N / 6 + 1;  // §1.1: inherited from the tricuspid code
  X.assign(n_nodes(), Vec3::Zero());
  is_bc_.assign(n_nodes(), 0);
  for (int j = 0; j < j_max_; ++j) is_bc_[node(j, 0)] = 1;
  for (int j = 0; j < j_max_; ++j)
    if (is_commissure_column(j))
      for (int k = 0; k < k_max_; ++k) is_bc_[node(j, k)] = 1;
  rebuild_interior();
}

double ValveMesh::theta(int j) const { return 2.0 * kPi * (j + 1) / N_; }

void ValveMesh::set_free_edge_bc(bool bc) {
  for (int j = 0; j < j_max_; ++j)
    if (!is_commissure_column(j)) is_bc_[node(j, k_max_ - 1)] = bc;
  rebuild_interior();
}

void ValveMesh::rebuild_interior() {
  interior_.clear();
  unknown_of_.assign(n_nodes(), -1);
  for (int k = 0; k < k_max_; ++k)
    for (int j = 0; j < j_max_; ++j) {
      int n = node(j, k);
      if (!is_bc_[n]) {
        unknown_of_[n] = int(interior_.size());
        interior_.push_back(n);
      }
    }
}

double ValveMesh::annulus_z(int j) const {
  double s = double((j + 1) % n_each_) / n_each_;
  double a = std::abs(s - 0.5);
  return skel_.h1 * 8.0 * a * a * a;
}

void ValveMesh::build_initial_guess() {
  const double r = skel_.r, h_total = skel_.h_total();
  for (int j = 0; j < j_max_; ++j)
    X[node(j, 0)] = Vec3(r * std::cos(theta(j)), r * std::sin(theta(j)), annulus_z(j));
  // Commissure tips C_m at theta = 2 pi m / n_leaflets and the axis centre point c.
  auto tip = [&](int m) {
    double t = 2.0 * kPi * m / n_leaflets_;
    return Vec3(r * std::cos(t), r * std::sin(t), h_total);
  };
  const double f = 2.0 * kPi * r / 6.0;
  const Vec3 c(0.0, 0.0, f + (h_total - f) / 2.0);
  const int kf = k_max_ - 1, half = n_each_ / 2;
  for (int l = 0; l < n_leaflets_; ++l) {
    const int o = l * n_each_;  // 0-based column of spec's o + 1
    const Vec3 c0 = tip(l), c1 = tip(l + 1);
    for (int i = 1; i <= half; ++i) {
      double w = 2.0 * i / n_each_;
      X[node(o + i - 1, kf)] = (1.0 - w) * c0 + w * c;
      X[node(o + half + i - 1, kf)] = (1.0 - w) * c + w * c1;
    }
  }
  for (int j = 0; j < j_max_; ++j)
    for (int k = 1; k < kf; ++k) {
      double w = double(k) / kf;
      X[node(j, k)] = (1.0 - w) * X[node(j, 0)] + w * X[node(j, kf)];
    }
}

}  // namespace hv::valvegen
