#include "fsirun/fluid/navier_stokes.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "fsirun/fluid/convection.h"
#include "fsirun/fluid/deterministic_sum.h"
#include "fsirun/fluid/guard_scan.h"
#include "fsirun/fluid/viscous.h"

namespace hv::fsi {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

NavierStokes::NavierStokes(const MacGrid& g, const BoxBoundary& bc, FluidProperties props,
                           PressureSolverOptions popt)
    : g_(g), bc_(bc), props_(props), psolve_(g, bc, popt), ghost_fill_(g, bc) {
  s_.u.resize(g);
  s_.h_prev.resize(g);
  s_.p.assign(g.n_cells(), 0.0);
  u_prev_.resize(g);
  pad_.resize(g);
  apply_velocity_conditions(s_.u);
  u_prev_ = s_.u;
  if (props_.crank_nicolson) helmholtz_ = std::make_unique<PeriodicHelmholtz>(g_);  // periodic only
}

void NavierStokes::set_damping(int d, std::vector<double> kappa) {
  if (!kappa.empty() && kappa.size() != g_.n_faces(d))
    throw std::invalid_argument("damping array of component " + std::to_string(d) +
                                " has the wrong size");
  if (props_.crank_nicolson)
    for (double k : kappa)
      if (k != 0.0)
        throw std::invalid_argument("Crank-Nicolson viscosity does not take a damping field");
  kappa_[d] = std::move(kappa);
  darcy_dt_ = 0.0;  // stale
}

void NavierStokes::set_variable_damping(std::array<std::vector<size_t>, 3> dofs) {
  for (int d = 0; d < 3; ++d)
    for (size_t i : dofs[d])
      if (i >= g_.n_faces(d))
        throw std::invalid_argument("variable damping DOF " + std::to_string(i) + " of component " +
                                    std::to_string(d) + " is outside the grid");
  variable_damping_ = std::move(dofs);
  darcy_dt_ = 0.0;  // stale
}

GhostRule NavierStokes::ghost_rule(int component, int axis, int side) const {
  if (g_.periodic[axis]) return GhostRule::kPeriodic;
  if (component != axis) return GhostRule::kOdd;
  const FaceKind k = bc_.kind(face_id(axis, side));
  // A mixed face is even inside its openings and odd on its wall part; the structures that
  // touch a mixed face (inlet/outlet rings) lie in the openings, so report the opening rule.
  // The position-dependent rule is ghost_rule_at() in boundary_ghosts.h.
  return (k == FaceKind::kTraction || k == FaceKind::kMixed) ? GhostRule::kEven : GhostRule::kOdd;
}

// u_n = g on velocity faces, u_n = 0 on the wall part of mixed faces.
void NavierStokes::apply_velocity_conditions(FaceField& u) const {
  apply_velocity_conditions(u, 0, std::numeric_limits<int>::max());
}

// The DOFs of face planes k_lo..k_hi (z index): the x and y faces' rows there, the z faces if
// their plane (0 or n_z) is in the range.
void NavierStokes::apply_velocity_conditions(FaceField& u, int k_lo, int k_hi) const {
  for (int f = 0; f < 6; ++f) {
    const FaceKind kind = bc_.kind(f);
    if (kind != FaceKind::kVelocity && kind != FaceKind::kMixed) continue;
    const int axis = f / 2, side = f % 2;
    const auto ta = tangential_axes(axis);  // ta[1] is z for the x and y faces
    int b0 = 0, b1 = g_.n[ta[1]];
    if (axis == 2) {
      const int kz = side ? g_.n[2] : 0;
      if (kz < k_lo || kz > k_hi) continue;
    } else {
      b0 = std::max(b0, k_lo), b1 = int(std::min<long>(b1, long(k_hi) + 1));
    }
    const double gval = kind == FaceKind::kVelocity ? bc_.face(f).normal_velocity : 0.0;
    const auto& cls = bc_.cell_class(f);
    for (int b = b0; b < b1; ++b)
      for (int a = 0; a < g_.n[ta[0]]; ++a) {
        if (kind == FaceKind::kMixed && cls[a + bc_.stride(f) * b] >= 0) continue;
        std::array<int, 3> idx{};
        idx[axis] = side ? g_.n[axis] : 0;
        idx[ta[0]] = a;
        idx[ta[1]] = b;
        u.c[axis][g_.face_index(axis, idx[0], idx[1], idx[2])] = gval;
      }
  }
}

void NavierStokes::advance(double dt) {
  if (zero_force_.c[0].empty()) {
    zero_force_.c = {};  // empty components mean f = 0
  }
  advance(zero_force_, dt);
}

// The step as fsi-spec.md §4.1-4.3 states it (navier_stokes.h): five named stages.
void NavierStokes::advance(const FaceField& body_force, double dt) {
  check_viscous_stability(dt);
  std::swap(s_.u, u_prev_);  // u_prev_ = u^n; s_.u becomes the work array for u*
  fill_ghosts();             // 1. ghosts of u^n
  explicit_convection();     // 2. -rho N^n (where not fused)
  const bool rhs_ready = predict_velocity(body_force, dt);  // 3. u* (AB2, implicit damping)
  solve_pressure(dt, rhs_ready);                            // 4. L phi = (rho/dt) div u*
  correct_velocity(dt);                                     // 5. u^{n+1} = u* - (dt/rho) grad phi
  s_.t += dt;
  ++s_.step;
  ++times_.steps;
}

// Explicit terms by AB2 need nu dt / h^2 <= 1/12 (Crank-Nicolson has no such limit).
void NavierStokes::check_viscous_stability(double dt) const {
  const double nu_dt_h2 = props_.mu / props_.rho * dt / (g_.h * g_.h);
  if (!(dt > 0.0) || (!props_.crank_nicolson && nu_dt_h2 > kMaxViscousNumber))
    throw hv::GuardError(
        "explicit (AB2) viscosity unstable: nu dt / h^2 = " + std::to_string(nu_dt_h2) +
        " > 1/12 (dt " + std::to_string(dt) + " s, h " + std::to_string(g_.h) + " cm)");
}

// 1. The padded u^n with its ghost layers from the box conditions (boundary_ghosts.h). The
// projection of the last step wrote the padded copy and, plane by plane, its ghosts; they are
// filled again only where u was written in between or a wall's normal velocity changed.
void NavierStokes::fill_ghosts() {
  const auto t0 = Clock::now();
  if (!pad_current_ || !ghosts_current_ || GhostFill::wall_velocities(bc_) != ghost_wall_velocity_)
    ghost_fill_.fill(bc_, u_prev_, pad_, /*copy_interior=*/!pad_current_);
  ghosts_current_ = false;  // the projection refills them
  times_.ghosts += since(t0);
}

// 2. s_.u = -rho N^n (convection.h) as a pass of its own where the momentum pass does not
// take it row by row; 0 for Stokes flow.
void NavierStokes::explicit_convection() {
  const auto t0 = Clock::now();
  if (props_.stokes) {
    for (auto& c : s_.u.c) std::fill(c.begin(), c.end(), 0.0);
  } else if (!props_.fuse_convection) {
    convective_term(g_, pad_, props_.rho, s_.u, props_.convection);  // s_.u = -rho N^n
  }
  times_.convection += since(t0);
}

// 3. (rho/dt + kappa) u* = (rho/dt) u^n + f + 3/2 H^n - 1/2 H^{n-1} with H = -rho N + mu L u
// (viscous.h; forward Euler on step 0, H = 0 in the Darcy region, grad p^n carried through the
// damping), then u* = g on the wall normal DOFs. Returns whether the pass also wrote the
// pressure solve's right-hand side.
bool NavierStokes::predict_velocity(const FaceField& body_force, double dt) {
  const auto t0 = Clock::now();
  const bool fused = !props_.stokes && props_.fuse_convection;
  MomentumArgs ma;
  ma.rho = props_.rho;
  ma.mu = props_.mu;
  ma.dt = dt;
  ma.first_step = s_.step == 0;
  ma.f_const = const_force_;
  ma.p_prev = props_.pressure_consistent_damping
                  ? s_.p.data()
                  : nullptr;  // p^n: pressure-consistent damping (viscous.h)
  ma.fused_convection = fused;
  ma.convection = props_.convection;
  if (fused && props_.darcy_kappa_dt_min > 0.0) {
    if (darcy_dt_ != dt) update_darcy_region(dt);
    for (int d = 0; d < 3; ++d)
      ma.darcy_rows[d] = darcy_.rows[d].empty() ? nullptr : darcy_.rows[d].data();
  }
  ma.crank_nicolson = props_.crank_nicolson;
  // Without a Helmholtz solve after the pass (Crank-Nicolson), u*'s wall conditions and its
  // divergence (the pressure solve's right-hand side) are taken plane by plane inside the
  // momentum pass while the planes are in cache (the values are those of separate passes).
  struct FusedDivergence : MomentumPlaneHook {
    NavierStokes* ns;
    double scale;
    void plane_done(int k, int k0) override {
      ns->apply_velocity_conditions(ns->s_.u, k, k);
      // Cell plane k - 1 needs face planes k - 1 and k (this chunk's).
      if (k - 1 >= k0) ns->divergence_plane(ns->s_.u, ns->psolve_.negated_rhs(), scale, k - 1);
    }
    void chunk_done(int /*k0*/, int k1) override {
      // The chunk's last cell plane needs the next chunk's first face plane (or plane 0 of a
      // periodic z axis).
      if (k1 - 1 < ns->g_.n[2])
        ns->divergence_plane(ns->s_.u, ns->psolve_.negated_rhs(), scale, k1 - 1);
    }
  };
  FusedDivergence hook;
  hook.ns = this;
  hook.scale = -props_.rho / dt;  // b = -(rho/dt) div u* (solve_pressure())
  const bool fuse_div = !helmholtz_ && props_.fuse_divergence;
  viscous_ab2_and_damping(g_, pad_, body_force, kappa_, ma, s_.h_prev, s_.u,
                          fuse_div ? &hook : nullptr);
  if (helmholtz_)  // (rho/dt - mu/2 L) u* = work, per component
    for (int d = 0; d < 3; ++d)
      helmholtz_->solve(s_.u.c[d].data(), props_.rho / dt, 0.5 * props_.mu);
  if (!fuse_div) apply_velocity_conditions(s_.u);
  times_.viscous += since(t0);
  return fuse_div;
}

void NavierStokes::update_darcy_region(double dt) {
  DarcyRegion r = hv::fsi::darcy_region(g_, kappa_, dt, props_.rho, props_.darcy_kappa_dt_min,
                                        props_.darcy_margin_cells, variable_damping_);
  // H^{n-1} is 0 in the old region but not stored: store it where a DOF leaves the region.
  for (int d = 0; d < 3; ++d) {
    const auto& old = darcy_.rows[d];
    if (old.empty()) continue;
    const int mx = g_.face_dims(d)[0];
    for (size_t row = 0; row < old.size(); ++row) {
      double* h = s_.h_prev.c[d].data() + row * size_t(mx);
      const DarcyRow now = r.rows[d].empty() ? DarcyRow{0, mx, 0.0} : r.rows[d][row];
      for (int i = now.first; i < now.last; ++i)
        if (i < old[row].first || i >= old[row].last) h[i] = 0.0;
    }
  }
  darcy_ = std::move(r);
  darcy_dt_ = dt;
}

void NavierStokes::divergence(const FaceField& u, CellField& div, double scale) const {
#pragma omp parallel for schedule(static) if (use_threads(g_.n_cells()))
  for (int k = 0; k < g_.n[2]; ++k) divergence_plane(u, div, scale, k);
}

void NavierStokes::divergence_plane(const FaceField& u, CellField& div, double scale, int k) const {
  const int nx = g_.n[0], ny = g_.n[1], nz = g_.n[2];
  const double ih = 1.0 / g_.h;
  const auto m0 = g_.face_dims(0), m1 = g_.face_dims(1), m2 = g_.face_dims(2);
  const bool px = g_.periodic[0], py = g_.periodic[1], pz = g_.periodic[2];
  for (int j = 0; j < ny; ++j) {
    const double* u0 = u.c[0].data() + (size_t(k) * m0[1] + j) * m0[0];
    const int jp = (j + 1 == ny && py) ? 0 : j + 1;
    const int kp = (k + 1 == nz && pz) ? 0 : k + 1;
    const double* v0 = u.c[1].data() + (size_t(k) * m1[1] + j) * m1[0];
    const double* v1 = u.c[1].data() + (size_t(k) * m1[1] + jp) * m1[0];
    const double* w0 = u.c[2].data() + (size_t(k) * m2[1] + j) * m2[0];
    const double* w1 = u.c[2].data() + (size_t(kp) * m2[1] + j) * m2[0];
    double* out = div.data() + g_.cell_index(0, j, k);
    for (int i = 0; i < nx - 1; ++i)
      out[i] = ((u0[i + 1] - u0[i] + v1[i] - v0[i] + w1[i] - w0[i]) * ih) * scale;
    const int i = nx - 1;
    const double ue = px ? u0[0] : u0[i + 1];
    out[i] = ((ue - u0[i] + v1[i] - v0[i] + w1[i] - w0[i]) * ih) * scale;
  }
}

// 4. L phi = (rho/dt) div u*, phi = p_b on traction faces and openings, dphi/dn = 0 on walls
// (pressure_solver.h). The right-hand side is written as b = -(rho/dt) div u* into the
// solver's own buffer (x * -s is -(x * s) exactly); rhs_ready: the momentum pass wrote it.
void NavierStokes::solve_pressure(double dt, bool rhs_ready) {
  auto t0 = Clock::now();
  const double rdt = props_.rho / dt;
  if (!rhs_ready) {
    divergence(s_.u, psolve_.negated_rhs(), -rdt);
    times_.divergence += since(t0);
  }
  t0 = Clock::now();
  last_report_ = psolve_.solve_negated(s_.p, bc_);
  times_.pressure += since(t0);
  times_.pressure_iterations += last_report_.iterations;
}

// 5. u^{n+1} = u* - (dt/rho) grad phi on every face whose velocity is not prescribed,
// p^{n+1/2} = phi. The same pass writes the padded copy of u^{n+1} for the next step, fills
// its ghost layers plane by plane, and takes the run guards' scans (max |u|, finite p).
void NavierStokes::correct_velocity(double dt) {
  const bool par = use_threads(g_.n_cells());
  const auto t0 = Clock::now();
  const double c = dt / props_.rho / g_.h;
  const CellField& phi = s_.p;
  const int nx = g_.n[0], ny = g_.n[1];
  double u_max = 0.0, u_zero = 0.0, p_max = 0.0, p_zero = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto m = g_.face_dims(d);
    const bool per = g_.periodic[d];
    const int nd = g_.n[d];
    const long cs = d == 0 ? 1 : d == 1 ? long(nx) : long(nx) * ny;  // cell stride along d
    double* ud = s_.u.c[d].data();
    const int f_lo = face_id(d, 0), f_hi = face_id(d, 1);
    // Boundary DOF: only where phi is Dirichlet (traction face / opening):
    // grad phi = (phi_0 - p_b) / (h/2) at the lower face, (p_b - phi_{n-1}) / (h/2) at the upper.
    auto boundary = [&](double* q, bool lower, int a, int b, double p0) {
      const int f = lower ? f_lo : f_hi;
      if (!bc_.pressure_dirichlet(f, a, b)) return;
      const double pb = bc_.boundary_pressure(f, a, b);
      *q -= c * 2.0 * (lower ? p0 - pb : pb - p0);
    };
    // Each finished row is also written into the padded copy of u, which the next step's
    // momentum pass reads (stored in the same loop; a copy of its own would read u again).
    const PaddedComponent& pc = pad_.c[d];
    double* pad_base = pad_.c[d].v.data();
    // The interior loops store each new value in both (the row of u and its padded copy).
    auto row_update = [&](double* q, double* qp, int j, int k) {
      if (d == 0) {  // u^{n+1} = u* - (dt/rho) grad phi along the row
        const double* pr = phi.data() + (size_t(k) * ny + j) * nx;
        for (int i = 1; i < nx; ++i) qp[i] = q[i] = q[i] - c * (pr[i] - pr[i - 1]);
        if (per) {
          q[0] -= c * (pr[0] - pr[nx - 1]);
        } else {
          boundary(q, true, j, k, pr[0]);
          boundary(q + nx, false, j, k, pr[nx - 1]);
          qp[nx] = q[nx];
        }
        qp[0] = q[0];
        return;
      }
      const int id = d == 1 ? j : k;  // face index along d
      if ((id > 0 && id < nd) || per) {
        const double* pp =
            phi.data() + (size_t(d == 2 ? id : k) * ny + (d == 1 ? id : j)) * nx;  // cell above
        const double* pm = id == 0 ? pp + size_t(cs) * size_t(nd - 1) : pp - cs;
        for (int i = 0; i < nx; ++i) qp[i] = q[i] = q[i] - c * (pp[i] - pm[i]);
        return;
      }
      // A boundary row of faces (id = 0 or n_d): tangential indices (i, k) for y, (i, j) for z.
      const bool lower = id == 0;
      const int cell_d = lower ? 0 : nd - 1;
      const double* pr =
          phi.data() + (size_t(d == 2 ? cell_d : k) * ny + (d == 1 ? cell_d : j)) * nx;
      for (int i = 0; i < nx; ++i) boundary(q + i, lower, i, d == 1 ? k : j, pr[i]);
      std::memcpy(qp, q, sizeof(double) * size_t(nx));
    };
    // The run guards' scans (max |u|, finite p) ride along on each plane just finished (in
    // cache): the x pass reads every plane of phi once.
    const size_t plane = size_t(m[0]) * size_t(m[1]);
#pragma omp parallel for schedule(static) if (par) reduction(max : u_max, p_max) reduction(+ : u_zero, p_zero)
    for (int k = 0; k < m[2]; ++k) {
      for (int j = 0; j < m[1]; ++j) {
        double* q = ud + (size_t(k) * m[1] + j) * m[0];
        row_update(q, pad_base + pc.at(0, j, k), j, k);
      }
      guard_scan_row(ud + size_t(k) * plane, plane, u_max, u_zero);
      if (d == 0) guard_scan_row(phi.data() + size_t(k) * ny * nx, size_t(ny) * nx, p_max, p_zero);
      if (props_.fuse_ghosts) ghost_fill_.fill_plane(bc_, d, k, pad_);  // the plane is in cache
    }
    if (props_.fuse_ghosts) ghost_fill_.fill_z(bc_, d, pad_);
  }
  if (props_.fuse_ghosts)
    ghosts_current_ = true, ghost_wall_velocity_ = GhostFill::wall_velocities(bc_);
  u_scan_.max_abs = u_max, u_scan_.zero_sum = u_zero;
  p_scan_.max_abs = p_max, p_scan_.zero_sum = p_zero;
  pad_current_ = true;
  times_.projection += since(t0);
}

double NavierStokes::max_velocity() const {
  if (pad_current_) return u_scan_.max_abs_or_nan();  // u unchanged since the projection
  double m = 0.0;
  for (const auto& c : s_.u.c) {
    const double mc = guard_scan(c.data(), c.size()).max_abs_or_nan();
    if (!(mc == mc)) return mc;
    m = std::max(m, mc);
  }
  return m;
}

bool NavierStokes::pressure_finite() const {
  if (pad_current_) return p_scan_.finite();
  return guard_scan(s_.p.data(), s_.p.size()).finite();
}

double NavierStokes::max_divergence() const {
  CellField div(g_.n_cells());
  divergence(s_.u, div);
  return guard_scan(div.data(), div.size()).max_abs_or_nan();
}

double NavierStokes::kinetic_energy() const {
  double e = 0.0;
  for (int d = 0; d < 3; ++d)
    e += deterministic_dot(s_.u.c[d].data(), s_.u.c[d].data(), s_.u.c[d].size());
  return 0.5 * props_.rho * e * g_.h * g_.h * g_.h;
}

double NavierStokes::face_flux(int f, int opening) const {
  const int axis = f / 2, side = f % 2;
  if (g_.periodic[axis]) return 0.0;
  const auto ta = tangential_axes(axis);
  const auto& cls = bc_.cell_class(f);
  double q = 0.0;
  for (int b = 0; b < g_.n[ta[1]]; ++b)
    for (int a = 0; a < g_.n[ta[0]]; ++a) {
      if (opening >= 0 && cls[a + bc_.stride(f) * b] != opening) continue;
      std::array<int, 3> idx{};
      idx[axis] = side ? g_.n[axis] : 0;
      idx[ta[0]] = a;
      idx[ta[1]] = b;
      q += s_.u.c[axis][g_.face_index(axis, idx[0], idx[1], idx[2])];
    }
  return (side ? 1.0 : -1.0) * q * g_.h * g_.h;  // outward normal +-e_axis
}

}  // namespace hv::fsi
