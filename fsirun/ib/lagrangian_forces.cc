#include "fsirun/ib/lagrangian_forces.h"

#include <cmath>
#include <stdexcept>

#include "common/structure_io.h"

namespace hv::fsi::ib {

namespace {

// T(R) of one law, branch-free in the caller's loop via the template parameter.
template <int kFn>
inline double law(double kappa, double rest, double b, double R) {
  if constexpr (kFn == 0) {
    return kappa * (R - rest);  // T = kappa (R - L0)
  } else if constexpr (kFn == 2 || kFn == 3) {
    const double E = R / rest - 1.0;                   // strain
    return E > 0.0 ? kappa * std::expm1(b * E) : 0.0;  // T = kappa (e^{bE} - 1)
  } else {
    const double E = R / rest - 1.0;
    return E < 0.0 ? kappa * E : 0.0;  // T = kappa E, compression only
  }
}

template <int kFn>
void spring_terms(const SpringGroup& g, const std::vector<Vec3>& X, Vec3* out) {
  const size_t n = g.size();
  const uint32_t* m = g.master.data();
  const uint32_t* s = g.slave.data();
  const double* kap = g.kappa.data();
  const double* L0 = g.rest.data();
  const double b = g.b;
#pragma omp parallel for schedule(static) if (n > 20000)
  for (size_t q = 0; q < n; ++q) {
    const Vec3 D = X[s[q]] - X[m[q]];  // D = X_s - X_m
    const double R = D.norm();
    const double T = law<kFn>(kap[q], L0[q], b, R);
    out[q] = R > 0.0 ? Vec3((T / R) * D) : Vec3::Zero();  // T D / R, the force on the master
  }
}

}  // namespace

double LagrangianForces::tension(int fn, double kappa, double rest, double b, double R) {
  switch (fn) {
    case 0:
      return law<0>(kappa, rest, b, R);
    case 2:
      return law<2>(kappa, rest, b, R);
    case 3:
      return law<3>(kappa, rest, b, R);
    case 4:
      return law<4>(kappa, rest, b, R);
  }
  throw std::invalid_argument("unsupported spring function " + std::to_string(fn));
}

double LagrangianForces::spring_energy(int fn, double kappa, double rest, double b, double R) {
  switch (fn) {
    case 0:
      return 0.5 * kappa * (R - rest) * (R - rest);
    case 2:
    case 3: {
      const double E = R / rest - 1.0;
      return E > 0.0 ? kappa * (rest / b * std::expm1(b * E) - (R - rest)) : 0.0;
    }
    case 4: {
      const double E = R / rest - 1.0;
      return E < 0.0 ? 0.5 * kappa * rest * E * E : 0.0;
    }
  }
  throw std::invalid_argument("unsupported spring function " + std::to_string(fn));
}

SpringGroup& LagrangianForces::group(int fn, double b) {
  for (auto& g : groups_)
    if (g.fn == fn && g.b == b) return g;
  groups_.push_back({});
  groups_.back().fn = fn;
  groups_.back().b = b;
  return groups_.back();
}

void LagrangianForces::add_springs(const std::vector<hv::Spring>& springs, uint32_t offset,
                                   double b_circ, double b_rad, const std::string& label) {
  for (size_t q = 0; q < springs.size(); ++q) {
    const hv::Spring& s = springs[q];
    const std::string where = (s.line > 0 ? label + ":" + std::to_string(s.line) : label) +
                              ": spring " + std::to_string(q) + " (" + std::to_string(s.i) + ", " +
                              std::to_string(s.j) + ")";
    if (s.fn != 0 && s.fn != 2 && s.fn != 3 && s.fn != 4)
      throw std::invalid_argument(where + ": force function " + std::to_string(s.fn) +
                                  " is not supported (0 linear, 2/3 exponential, 4 compressive)");
    if (s.fn != 0 && !(s.rest > 0.0))
      throw std::invalid_argument(where + ": function " + std::to_string(s.fn) +
                                  " needs a positive rest length");
    double b = 0.0;
    if (s.fn == 2 || s.fn == 3) {
      b = s.fn == 2 ? b_circ : b_rad;
      if (!(b > 0.0))
        throw std::invalid_argument(where + ": function " + std::to_string(s.fn) + " needs " +
                                    (s.fn == 2 ? "b_circ" : "b_rad") +
                                    " > 0 (from the valve manifest or the structure's YAML)");
    }
    SpringGroup& g = group(s.fn, b);
    g.master.push_back(offset + uint32_t(s.i));
    g.slave.push_back(offset + uint32_t(s.j));
    g.kappa.push_back(s.kappa);
    g.rest.push_back(s.rest);
  }
  spring_buffer_.resize(n_springs());
}

void LagrangianForces::add_targets(const std::vector<hv::Target>& targets, uint32_t offset,
                                   const std::vector<Vec3>& X) {
  for (const auto& t : targets) {
    const uint32_t k = offset + uint32_t(t.idx);
    targets_.idx.push_back(k);
    targets_.kappa.push_back(t.kappa);
    targets_.eta.push_back(t.eta);
    targets_.anchor.push_back(X.at(k));
  }
}

void LagrangianForces::add_beams(const std::vector<hv::Beam>& beams, uint32_t offset) {
  for (const auto& b : beams) {
    beams_.prev.push_back(offset + uint32_t(b.prev));
    beams_.master.push_back(offset + uint32_t(b.master));
    beams_.next.push_back(offset + uint32_t(b.next));
    beams_.bend.push_back(b.bend);
    beams_.curvature.push_back(b.has_curvature ? b.curvature : Vec3::Zero());
  }
  beam_buffer_.resize(beams_.size());
}

size_t LagrangianForces::n_springs() const {
  size_t n = 0;
  for (const auto& g : groups_) n += g.size();
  return n;
}

void LagrangianForces::compute(const std::vector<Vec3>& X, const std::vector<Vec3>& U,
                               std::vector<Vec3>& F) {
  const size_t n = X.size();
  if (F.size() != n) F.resize(n);
  std::fill(F.begin(), F.end(), Vec3::Zero());
  // Springs: per-spring T D/R in parallel (the law chosen once per group), then accumulated
  // in file order so the sums do not depend on the thread count.
  size_t base = 0;
  for (const auto& g : groups_) {
    Vec3* out = spring_buffer_.data() + base;
    switch (g.fn) {
      case 0:
        spring_terms<0>(g, X, out);
        break;
      case 2:
        spring_terms<2>(g, X, out);
        break;
      case 3:
        spring_terms<3>(g, X, out);
        break;
      default:
        spring_terms<4>(g, X, out);
        break;
    }
    for (size_t q = 0; q < g.size(); ++q) {
      F[g.master[q]] += out[q];  // F_m += T D/R
      F[g.slave[q]] -= out[q];   // F_s -= T D/R
    }
    base += g.size();
  }
  // Beams: G = K (X_q + X_p - 2 X_m - c); F_m += 2G, F_p -= G, F_q -= G.
  const size_t nb = beams_.size();
#pragma omp parallel for schedule(static) if (nb > 20000)
  for (size_t q = 0; q < nb; ++q)
    beam_buffer_[q] = beams_.bend[q] * (X[beams_.next[q]] + X[beams_.prev[q]] -
                                        2.0 * X[beams_.master[q]] - beams_.curvature[q]);
  for (size_t q = 0; q < nb; ++q) {
    F[beams_.master[q]] += 2.0 * beam_buffer_[q];
    F[beams_.prev[q]] -= beam_buffer_[q];
    F[beams_.next[q]] -= beam_buffer_[q];
  }
  // Targets: F += kappa (X_target - X) - eta U (one term per target, in file order).
  const bool have_u = U.size() == n;
  for (size_t q = 0; q < targets_.size(); ++q) {
    const uint32_t k = targets_.idx[q];
    F[k] += targets_.kappa[q] * (targets_.anchor[q] - X[k]);
    if (have_u && targets_.eta[q] != 0.0) F[k] -= targets_.eta[q] * U[k];
  }
}

double LagrangianForces::energy(const std::vector<Vec3>& X) const {
  double e = 0.0;
  for (const auto& g : groups_)
    for (size_t q = 0; q < g.size(); ++q)
      e += spring_energy(g.fn, g.kappa[q], g.rest[q], g.b, (X[g.slave[q]] - X[g.master[q]]).norm());
  for (size_t q = 0; q < beams_.size(); ++q)
    e += 0.5 * beams_.bend[q] *
         (X[beams_.next[q]] + X[beams_.prev[q]] - 2.0 * X[beams_.master[q]] - beams_.curvature[q])
             .squaredNorm();
  for (size_t q = 0; q < targets_.size(); ++q)
    e += 0.5 * targets_.kappa[q] * (targets_.anchor[q] - X[targets_.idx[q]]).squaredNorm();
  return e;
}

}  // namespace hv::fsi::ib
