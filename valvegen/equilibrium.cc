#include "valvegen/equilibrium.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

namespace hv::valvegen {

namespace {
using Mat3 = Eigen::Matrix3d;

Mat3 cross_matrix(const Vec3& v) {
  Mat3 C;
  C << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return C;
}

void add_block(std::vector<Eigen::Triplet<double>>& t, int row, int col, const Mat3& B) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) t.emplace_back(3 * row + r, 3 * col + c, B(r, c));
}
}  // namespace

PressureStencil pressure_stencil_of(const ValveMesh& m, int n) {
  const int j = m.col(n), k = m.row(n);
  PressureStencil s;
  int replaced = 0;
  // j is periodic, so both j neighbours always exist.
  s.jp = m.node(m.j_next(j), k);
  s.jm = m.node(m.j_prev(j), k);
  s.kp = n;
  s.km = n;
  if (k + 1 < m.k_max())
    s.kp = m.node(j, k + 1);
  else
    ++replaced;
  if (k > 0)
    s.km = m.node(j, k - 1);
  else
    ++replaced;
  if (replaced > 1) throw std::logic_error("pressure stencil: both k neighbours missing");
  s.m = replaced == 0 ? 0.25 : 0.5;
  return s;
}

std::vector<PressureStencil> build_pressure_stencils(const ValveMesh& m) {
  std::vector<PressureStencil> out;
  out.reserve(m.interior().size());
  for (int n : m.interior()) out.push_back(pressure_stencil_of(m, n));
  return out;
}

template <class Law>
Equilibrium<Law>::Equilibrium(const ValveMesh& mesh, std::vector<Link> links, std::vector<Law> laws,
                              double p)
    : mesh_(mesh), links_(std::move(links)), laws_(std::move(laws)), p_(p) {
  if (links_.size() != laws_.size()) throw std::invalid_argument("Equilibrium: links/laws size");
  stencils_ = build_pressure_stencils(mesh_);
}

template <class Law>
void Equilibrium<Law>::residual(const std::vector<Vec3>& X, Eigen::VectorXd& F) const {
  const auto& interior = mesh_.interior();
  const auto& uk = mesh_.unknown_of();
  F.setZero(3 * Eigen::Index(interior.size()));
  for (size_t i = 0; i < interior.size(); ++i) {
    const PressureStencil& s = stencils_[i];
    const Vec3 A = X[s.jp] - X[s.jm], B = X[s.kp] - X[s.km];
    F.segment<3>(3 * i) += (p_ * s.m) * A.cross(B);
  }
  for (size_t l = 0; l < links_.size(); ++l) {
    const Link& ln = links_[l];
    const Vec3 d = X[ln.b] - X[ln.a];
    const double L = d.norm();
    double f, df;
    laws_[l].eval(L, f, df);
    const Vec3 force = (f / L) * d;  // on a, toward b
    if (uk[ln.a] >= 0) F.segment<3>(3 * uk[ln.a]) += force;
    if (uk[ln.b] >= 0) F.segment<3>(3 * uk[ln.b]) -= force;
  }
}

template <class Law>
template <class Sink>
void Equilibrium<Law>::assemble_jacobian(const std::vector<Vec3>& X, Sink& sink) const {
  const auto& uk = mesh_.unknown_of();
  const int n = int(mesh_.interior().size());
  for (int i = 0; i < n; ++i) {
    const PressureStencil& s = stencils_[i];
    const Vec3 A = X[s.jp] - X[s.jm], B = X[s.kp] - X[s.km];
    const double pm = p_ * s.m;
    const Mat3 CA = pm * cross_matrix(A), CB = pm * cross_matrix(B);
    if (uk[s.jp] >= 0) sink(i, uk[s.jp], -CB);
    if (uk[s.jm] >= 0) sink(i, uk[s.jm], CB);
    if (uk[s.kp] >= 0) sink(i, uk[s.kp], CA);
    if (uk[s.km] >= 0) sink(i, uk[s.km], -CA);
  }
  for (size_t l = 0; l < links_.size(); ++l) {
    const Link& ln = links_[l];
    const Vec3 d = X[ln.b] - X[ln.a];
    const double L = d.norm();
    double f, df;
    laws_[l].eval(L, f, df);
    const Vec3 tv = d / L;
    const Mat3 tt = tv * tv.transpose();
    const Mat3 G = -df * tt - (f / L) * (Mat3::Identity() - tt);
    const int ra = uk[ln.a], rb = uk[ln.b];
    if (ra >= 0) {
      sink(ra, ra, G);
      if (rb >= 0) sink(ra, rb, -G);
    }
    if (rb >= 0) {
      sink(rb, rb, G);
      if (ra >= 0) sink(rb, ra, -G);
    }
  }
}

template <class Law>
void Equilibrium<Law>::jacobian(const std::vector<Vec3>& X, SparseMatrix& J) const {
  const int n = int(mesh_.interior().size());
  if (pattern_.rows() != 3 * n) {
    // First call: triplets (duplicates summed), then the position of every emitted entry in the
    // compressed matrix, so later calls write values in place without sorting.
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(size_t(n) * 9 * 4 + links_.size() * 9 * 4);
    auto emit = [&](int row, int col, const Mat3& B) { add_block(t, row, col, B); };
    assemble_jacobian(X, emit);
    pattern_.resize(3 * n, 3 * n);
    pattern_.setFromTriplets(t.begin(), t.end());
    pattern_.makeCompressed();
    pos_.resize(t.size());
    const int* outer = pattern_.outerIndexPtr();
    const int* inner = pattern_.innerIndexPtr();
    for (size_t i = 0; i < t.size(); ++i) {
      const int c = t[i].col();
      pos_[i] = int(std::lower_bound(inner + outer[c], inner + outer[c + 1], t[i].row()) - inner);
    }
    J = pattern_;
    return;
  }
  if (J.rows() != pattern_.rows() || J.nonZeros() != pattern_.nonZeros() || !J.isCompressed())
    J = pattern_;
  double* v = J.valuePtr();
  std::fill(v, v + J.nonZeros(), 0.0);
  size_t k = 0;
  auto fill = [&](int, int, const Mat3& B) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) v[pos_[k++]] += B(r, c);
  };
  assemble_jacobian(X, fill);
}

template class Equilibrium<DecreasingTension>;
template class Equilibrium<ExponentialLaw>;

}  // namespace hv::valvegen
