#include "valvegen/free_edge.h"

#include <spdlog/spdlog.h>

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

namespace hv::valvegen {

namespace {

// Radial rest length S_j of column j.
std::vector<double> radial_rest_totals(const ValveMesh& m, const ReferenceConfig& ref) {
  std::vector<double> S(m.j_max(), 0.0);
  for (int j = 0; j < m.j_max(); ++j)
    for (int k = 0; k + 1 < m.k_max(); ++k) S[j] += ref.R_v[m.node(j, k)];
  return S;
}

Vec3 sin2_target(const Vec3& P, double lS, double a) {
  const double th = std::atan2(P.y(), P.x()), s = std::sin(th);
  const double y_fe = a * (s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0)) * s * s;
  const double dy = P.y() - y_fe;
  const double rad = lS * lS - dy * dy;
  return Vec3(P.x(), y_fe, P.z() + std::sqrt(std::max(rad, 0.0)));
}

// Free-edge polyline of leaflet l: commissure tip, then its N_each columns up to the next tip.
std::vector<int> free_edge_nodes(const ValveMesh& m, int l) {
  std::vector<int> nodes;
  const int kf = m.k_max() - 1;
  int j = l == 0 ? m.j_max() - 1 : l * m.n_each() - 1;
  for (int i = 0; i <= m.n_each(); ++i) {
    nodes.push_back(m.node(j, kf));
    j = m.j_next(j);
  }
  return nodes;
}

double polyline_length(const std::vector<Vec3>& X, const std::vector<int>& nodes) {
  double L = 0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) L += (X[nodes[i + 1]] - X[nodes[i]]).norm();
  return L;
}

double spread_of(const std::vector<double>& e, double* mean) {
  double mu = 0;
  for (double x : e) mu += x;
  mu /= double(e.size());
  double s = 0;
  for (double x : e) s += (x - mu) * (x - mu);
  if (mean) *mean = mu;
  return std::sqrt(s);  // NB: sum, not mean (§4.3)
}

// Place all non-commissure radial fibres straight toward targets Q (k = 1..k_max-1).
void place_fibres(ValveMesh& m, const ReferenceConfig& ref, double lr, const std::vector<Vec3>& Q) {
  for (int j = 0; j < m.j_max(); ++j) {
    if (m.is_commissure_column(j)) continue;
    const Vec3 P = m.X[m.node(j, 0)];
    const Vec3 u = (Q[j] - P).normalized();
    double s = 0;
    for (int k = 1; k < m.k_max(); ++k) {
      s += ref.R_v[m.node(j, k - 1)];
      m.X[m.node(j, k)] = P + lr * s * u;
    }
  }
}

}  // namespace

std::vector<double> free_edge_strains(const ValveMesh& m, const std::vector<Vec3>& X,
                                      const ReferenceConfig& ref, int l) {
  const auto nodes = free_edge_nodes(m, l);
  std::vector<double> e;
  for (size_t i = 0; i + 1 < nodes.size(); ++i)
    e.push_back((X[nodes[i + 1]] - X[nodes[i]]).norm() / ref.R_u[nodes[i]] - 1.0);
  return e;
}

double free_edge_length_residual(const ValveMesh& m, const ReferenceConfig& ref, double lr,
                                 double lc, double a) {
  const auto S = radial_rest_totals(m, ref);
  std::vector<Vec3> X = m.X;
  const int kf = m.k_max() - 1;
  const auto nodes = free_edge_nodes(m, 0);
  for (int j = 0; j < m.n_each() - 1; ++j)
    X[m.node(j, kf)] = sin2_target(m.X[m.node(j, 0)], lr * S[j], a);
  double L0 = 0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) L0 += ref.R_u[nodes[i]];
  return polyline_length(X, nodes) - lc * L0;
}

FreeEdgeReport place_free_edge(ValveMesh& m, const ReferenceConfig& ref,
                               const FreeEdgeSettings& st) {
  FreeEdgeReport rep;
  const double lr = st.lambda_r, r = m.skeleton().r;
  const int kf = m.k_max() - 1, ne = m.n_each();
  const auto S = radial_rest_totals(m, ref);
  const auto nodes0 = free_edge_nodes(m, 0);
  double L0 = 0;
  for (size_t i = 0; i + 1 < nodes0.size(); ++i) L0 += ref.R_u[nodes0[i]];

  // §4.2 scalar root on [a_lo, 2r].
  auto F = [&](double a) { return free_edge_length_residual(m, ref, lr, st.lambda_c, a); };
  const double a_lo = st.a_min.value_or(0.0), a_hi = 2.0 * r;
  rep.F_at_lo = F(a_lo);
  if (rep.F_at_lo >= 0.0) {
    rep.a_root = a_lo;
    rep.clamped = true;
  } else {
    const double F_hi = F(a_hi);
    if (F_hi < 0.0)
      throw std::runtime_error(
          "free edge: F(2r) < 0, the sin^2 family cannot reach the rest length");
    std::uintmax_t it = 200;
    auto tol = [](double x, double y) {
      return std::abs(x - y) <= 1e-15 * std::max(1.0, std::abs(x));
    };
    auto br = boost::math::tools::toms748_solve(F, a_lo, a_hi, rep.F_at_lo, F_hi, tol, it);
    rep.a_root = 0.5 * (br.first + br.second);
    rep.root_residual_rel = std::abs(F(rep.a_root)) / L0;
  }
  rep.a = st.a_min ? std::max(rep.a_root, *st.a_min) : rep.a_root;
  if (st.a_min && rep.a_root < *st.a_min) rep.clamped = true;

  // Initial targets Q(a) for all non-commissure columns (leaflet 2 by its own sign: mirror).
  std::vector<Vec3> Q(m.j_max());
  for (int j = 0; j < m.j_max(); ++j)
    Q[j] = m.is_commissure_column(j) ? m.X[m.node(j, kf)]
                                     : sin2_target(m.X[m.node(j, 0)], lr * S[j], rep.a);
  // Rest fractions of leaflet 0's free-edge links.
  std::vector<double> s_rest(ne + 1, 0.0), s_cur(ne + 1, 0.0);
  for (int i = 0; i < ne; ++i) s_rest[i + 1] = s_rest[i] + ref.R_u[nodes0[i]];
  for (double& x : s_rest) x /= s_rest[ne];

  std::vector<Vec3> poly(ne + 1);
  for (rep.iterations = 1; rep.iterations <= st.max_iterations; ++rep.iterations) {
    place_fibres(m, ref, lr, Q);  // 1. straight fibres to the current targets
    for (int i = 0; i <= ne; ++i) poly[i] = m.X[nodes0[i]];
    for (int i = 0; i < ne; ++i) s_cur[i + 1] = s_cur[i] + (poly[i + 1] - poly[i]).norm();
    for (double& x : s_cur) x /= s_cur[ne];
    // 3. re-space: targets at the rest fractions along the current polyline.
    int seg = 0;
    for (int j = 0; j < ne - 1; ++j) {
      const double s = s_rest[j + 1];
      while (seg + 1 < ne && s_cur[seg + 1] < s) ++seg;
      const double w = (s - s_cur[seg]) / (s_cur[seg + 1] - s_cur[seg]);
      Q[j] = (1.0 - w) * poly[seg] + w * poly[seg + 1];
      // Other leaflets: rotated copies about z (pi for the bicuspid valve).
      for (int l = 1; l < m.n_leaflets(); ++l) {
        const double ang = 2.0 * 3.14159265358979323846 * l / m.n_leaflets();
        const double c = std::cos(ang), sn = std::sin(ang);
        Q[l * ne + j] = Vec3(c * Q[j].x() - sn * Q[j].y(), sn * Q[j].x() + c * Q[j].y(), Q[j].z());
      }
    }
    for (int j = 0; j < m.j_max(); ++j)
      if (!m.is_commissure_column(j)) m.X[m.node(j, kf)] = Q[j];
    // 4. strain spread of leaflet 0 with the free edge at the targets.
    rep.strain_spread = spread_of(free_edge_strains(m, m.X, ref, 0), nullptr);
    if (rep.strain_spread < st.tol) {
      rep.respacing_converged = true;
      break;
    }
  }
  if (rep.iterations > st.max_iterations) rep.iterations = st.max_iterations;
  if (!rep.respacing_converged)
    spdlog::warn("free edge: strain spread {:.3e} after {} re-spacing iterations (tol {:.1e})",
                 rep.strain_spread, rep.iterations, st.tol);
  // §4.4 final placement, free edge Dirichlet.
  place_fibres(m, ref, lr, Q);
  m.set_free_edge_bc(true);
  rep.final_spread = spread_of(free_edge_strains(m, m.X, ref, 0), &rep.mean_strain);
  rep.free_edge_length_cm = polyline_length(m.X, nodes0);
  rep.free_edge_rest_cm = L0;
  return rep;
}

}  // namespace hv::valvegen
