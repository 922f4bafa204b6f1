#include "fsirun/run/run_state.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/errors.h"

namespace hv::fsi {

namespace {

std::vector<double> flatten(const FaceField& f) {
  std::vector<double> v;
  for (int d = 0; d < 3; ++d) v.insert(v.end(), f.c[d].begin(), f.c[d].end());
  return v;
}

void unflatten(const aortic::Checkpoint& c, const std::string& name, FaceField& f) {
  const std::vector<double> v = c.get_doubles(name);
  size_t n = 0;
  for (int d = 0; d < 3; ++d) n += f.c[d].size();
  if (v.size() != n)
    throw InputError(c.source() + ": entry '" + name + "' has the wrong size for this grid");
  size_t o = 0;
  for (int d = 0; d < 3; ++d) {
    std::copy(v.begin() + long(o), v.begin() + long(o + f.c[d].size()), f.c[d].begin());
    o += f.c[d].size();
  }
}

}  // namespace

void set_initial_condition(const RunConfig& c, NavierStokes& ns) {
  const MacGrid& g = ns.grid();
  auto& u = ns.mutable_state().u;
  if (c.initial == "uniform") {
    for (int d = 0; d < 3; ++d) std::fill(u.c[d].begin(), u.c[d].end(), c.initial_velocity[d]);
  } else if (c.initial == "taylor_green") {
    const double kx = 2 * M_PI / (g.n[0] * g.h), ky = 2 * M_PI / (g.n[1] * g.h);
    for (int d = 0; d < 2; ++d) {
      const auto m = g.face_dims(d);
      for (int k = 0; k < m[2]; ++k)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            const auto x = g.face_position(d, i, j, k);
            const double sx = x[0] - g.lo[0], sy = x[1] - g.lo[1];
            u.c[d][g.face_index(d, i, j, k)] =
                d == 0 ? c.initial_amplitude * std::sin(kx * sx) * std::cos(ky * sy)
                       : -c.initial_amplitude * kx / ky * std::cos(kx * sx) * std::sin(ky * sy);
          }
    }
  }
  ns.apply_velocity_conditions(u);
  ns.mutable_state().p.assign(g.n_cells(), 0.0);
}

void save_fluid_state(const NavierStokes& ns, aortic::Checkpoint& c) {
  const FluidState& s = ns.state();
  c.put_doubles("fluid/u", flatten(s.u));
  c.put_doubles("fluid/h_prev", flatten(s.h_prev));
  c.put_doubles("fluid/p", s.p);
  c.put_double("fluid/t", s.t);
  c.put_int("fluid/step", s.step);
}

const FluidState& restore_fluid_state(const aortic::Checkpoint& c, NavierStokes& ns) {
  FluidState& s = ns.mutable_state();
  unflatten(c, "fluid/u", s.u);
  unflatten(c, "fluid/h_prev", s.h_prev);
  c.get_doubles_into("fluid/p", s.p.data(), s.p.size());
  s.t = c.get_double("fluid/t");
  s.step = long(c.get_int("fluid/step"));
  return ns.state();
}

void save_markers(const ib::IBMethod& ib, aortic::Checkpoint& c) {
  std::vector<double> X, U;
  for (const auto& x : ib.positions()) X.insert(X.end(), {x[0], x[1], x[2]});
  for (const auto& u : ib.velocities()) U.insert(U.end(), {u[0], u[1], u[2]});
  c.put_doubles("ib/X", X);
  c.put_doubles("ib/U", U);
}

void restore_markers(const aortic::Checkpoint& c, ib::IBMethod& ib, NavierStokes& ns) {
  const std::vector<double> X = c.get_doubles("ib/X");
  auto& P = ib.positions();
  if (X.size() != 3 * P.size())
    throw InputError(c.source() + ": marker count differs from this run");
  for (size_t i = 0; i < P.size(); ++i)
    P[i] = Eigen::Vector3d(X[3 * i], X[3 * i + 1], X[3 * i + 2]);
  ib.initialize(ns);
}

}  // namespace hv::fsi
