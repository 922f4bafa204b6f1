#include "valvegen/ibamr_output.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <cmath>

#include "valvegen/equilibrium.h"

namespace hv::valvegen {

namespace {
constexpr double kPi = 3.14159265358979323846;

Vec3 layer_normal(const ValveMesh& m, const std::vector<Vec3>& X, int n) {
  const PressureStencil s = pressure_stencil_of(m, n);
  return ((X[s.jp] - X[s.jm]).cross(X[s.kp] - X[s.km])).normalized();
}

Spring make_spring(int a, int b, double kappa, double rest, int fn, bool flag) {
  Spring s;
  s.i = std::min(a, b);
  s.j = std::max(a, b);
  s.kappa = kappa;
  s.rest = rest;
  s.fn = fn;
  s.comment.assign(
      1, flag ? '1' : '0');  // assign(count, char): GCC 12 -Wrestrict false positive on literals
  return s;
}
}  // namespace

ValveStructures build_structures(const ValveCase& c, const ValveMesh& m0,
                                 const ReferenceConfig& ref) {
  ValveStructures out;
  ValveMesh m = m0;  // bc set is widened for copies > 0
  const int N = m.N(), jm = m.j_max(), km = m.k_max(), L = c.output.layers;
  const double r = m.skeleton().r, tb = c.design.tension_base(), du = m.du();
  const double ds = 2.0 * kPi * r / N;
  const double k_rel = tb * du;
  const double ds_e = c.output.thickness_cm / (L - 1);
  const double k_target = (8.0 / N) * (192.0 / N) * tb / L;
  const double kappa_cross = 2.0 * (384.0 / N) * (384.0 / N) * 1e4 / (256.0 * 256.0) * tb / L;
  const int stride = std::max(1, N / 128);
  Structure& S = out.leaflets;
  S.name = c.output.name;
  const int np = m.n_nodes();
  out.stretch_circ.assign(size_t(L) * np, 0.0);
  out.stretch_rad.assign(size_t(L) * np, 0.0);
  out.tension_circ.assign(size_t(L) * np, 0.0);
  out.tension_rad.assign(size_t(L) * np, 0.0);
  std::vector<int> n_circ(size_t(L) * np, 0), n_rad(size_t(L) * np, 0);

  std::vector<Vec3> normals(np);
  for (int n = 0; n < np; ++n) normals[n] = layer_normal(m0, m0.X, n);

  for (int cpy = 0; cpy < L; ++cpy) {
    const long off = long(S.vertices.size());
    out.counts.layer_offset.push_back(off);
    for (int n = 0; n < np; ++n) S.vertices.push_back(m0.X[n] - cpy * ds_e * normals[n]);
    for (int n = 0; n < np; ++n)
      if (m.is_bc()[n]) S.targets.push_back({int(off + n), k_target, 0.0});
    const long split_before = long(S.vertices.size());
    auto add_link = [&](int a, int b, bool circ) {
      if (m.is_bc()[a] && m.is_bc()[b]) return;
      const double kap = (circ ? ref.k_u[a] : ref.k_v[a]) / L;
      const double R = circ ? ref.R_u[a] : ref.R_v[a];
      if (kap == 0.0) {
        spdlog::warn("spring ({},{}) has kappa 0, skipped", a, b);
        return;
      }
      const int fn = circ ? 2 : 3;
      // MATLAB: mod(k, stride) == 1 (1-based k) for circ links, mod(j, stride) == 1 for radial.
      const bool flag = circ ? (m.row(a) + 1) % stride == 1 : (m.col(a) + 1) % stride == 1;
      const Vec3 xa = S.vertices[off + a], xb = S.vertices[off + b];
      const double len = (xb - xa).norm();
      // Point data: stretch and exponential-law tension of the link at both ends.
      const double E = len / R - 1.0;
      const double bb = circ ? ref.law.b_circ : ref.law.b_rad;
      const double T = E > 0 ? kap * L * (std::exp(bb * E) - 1.0) : 0.0;
      for (int e : {a, b}) {
        const size_t pi = size_t(cpy) * np + e;
        (circ ? out.stretch_circ : out.stretch_rad)[pi] += len / R;
        (circ ? out.tension_circ : out.tension_rad)[pi] += T;
        ++(circ ? n_circ : n_rad)[pi];
      }
      const int pieces = int(std::floor(len / ds));
      if (pieces < 2) {
        S.springs.push_back(make_spring(int(off + a), int(off + b), kap, R, fn, flag));
        return;
      }
      ++out.counts.split_links;
      int prev = int(off + a);
      for (int p = 1; p < pieces; ++p) {
        const int v = int(S.vertices.size());
        S.vertices.push_back(xa + (double(p) / pieces) * (xb - xa));
        S.springs.push_back(make_spring(prev, v, kap, R / pieces, fn, flag));
        prev = v;
      }
      S.springs.push_back(make_spring(prev, int(off + b), kap, R / pieces, fn, flag));
    };
    for (int k = 0; k < km; ++k)
      for (int j = 0; j < jm; ++j) {
        const int a = m.node(j, k);
        add_link(a, m.node(m.j_next(j), k), true);
        if (k + 1 < km) add_link(a, m.node(j, k + 1), false);
      }
    out.counts.split_vertices.push_back(long(S.vertices.size()) - split_before);
    if (cpy == 0) {
      // Meter ring (§6.3): flat at z = 0, one-index angular shift relative to the annulus.
      out.counts.ring_offset = long(S.vertices.size());
      out.counts.ring_count = jm;
      const int r0 = int(S.vertices.size());
      for (int j = 0; j < jm; ++j) {
        const double th = 2.0 * kPi * j / jm;
        S.vertices.push_back(Vec3(r * std::cos(th), r * std::sin(th), 0.0));
        S.targets.push_back({r0 + j, k_target, 0.0});
      }
      for (int j = 0; j < jm; ++j) {
        const int a = r0 + j, b = r0 + (j + 1) % jm;
        const double len = (S.vertices[b] - S.vertices[a]).norm();
        S.springs.push_back(make_spring(a, b, k_rel / len / L, len, 0, true));
      }
      S.instruments.meter_names = {"meter_0"};
      for (int j = 0; j < jm; ++j) S.instruments.points.push_back({r0 + j, 0, j});
      // Widen the commissure bc band twice (rows k >= 1): columns next to a bc point become bc.
      for (int pass = 0; pass < 2; ++pass) {
        std::vector<char> bc = m.is_bc();
        for (int k = 1; k < km; ++k)
          for (int j = 0; j < jm; ++j)
            if (m.is_bc()[m.node(j, k)]) {
              bc[m.node(m.j_next(j), k)] = 1;
              bc[m.node(m.j_prev(j), k)] = 1;
            }
        for (int n = 0; n < np; ++n) m.set_bc(n, bc[n]);
      }
      m.rebuild_interior();
    }
  }
  for (int cpy = 0; cpy + 1 < L; ++cpy)
    for (int j = 0; j < jm; ++j)
      for (int k = 0; k < km; ++k) {
        const int n = m.node(j, k);
        S.springs.push_back(make_spring(int(out.counts.layer_offset[cpy] + n),
                                        int(out.counts.layer_offset[cpy + 1] + n), kappa_cross,
                                        ds_e, 0, false));
      }
  for (size_t i = 0; i < n_circ.size(); ++i) {
    if (n_circ[i]) out.stretch_circ[i] /= n_circ[i], out.tension_circ[i] /= n_circ[i];
    if (n_rad[i]) out.stretch_rad[i] /= n_rad[i], out.tension_rad[i] /= n_rad[i];
  }
  out.counts.leaflet_vertices = long(S.vertices.size());

  // Scaffold (§6.4).
  Structure& C = out.scaffold;
  C.name = c.output.name + "_scaffold";
  const double h_total = m.skeleton().h_total();
  const int n_r = int(std::ceil(c.output.scaffold_thickness_cm / (10.0 / N))) + 1;
  const int n_th = int(std::lround(2.0 * kPi * r / ds));
  const int n_z = int(std::ceil(h_total / ds)) + 1;
  out.counts.scaffold_layers = n_r;
  auto z_max = [&](double th) {
    const double cs = std::abs(std::cos(th));
    return 0.2 + (h_total - 0.2) * cs * cs * cs;
  };
  std::vector<int> idx(size_t(n_z) * n_r * n_th, -1);
  auto id = [&](int iz, int ir, int it) -> int& {
    return idx[(size_t(iz) * n_r + ir) * n_th + it];
  };
  for (int iz = 0; iz < n_z; ++iz)
    for (int ir = 0; ir < n_r; ++ir)
      for (int it = 0; it < n_th; ++it) {
        const double th = 2.0 * kPi * it / n_th, z = iz * ds;
        if (z > z_max(th) + 1e-12) continue;
        const double rr = r + ir * ds;
        id(iz, ir, it) = int(C.vertices.size());
        C.vertices.push_back(Vec3(rr * std::cos(th), rr * std::sin(th), z));
        C.targets.push_back({id(iz, ir, it), k_target, 0.0});
      }
  auto link = [&](int a, int b) {
    if (a < 0 || b < 0) return;
    const double len = (C.vertices[b] - C.vertices[a]).norm();
    C.springs.push_back(make_spring(a, b, k_rel / len / L, len, 0, true));
  };
  for (int iz = 0; iz < n_z; ++iz)
    for (int ir = 0; ir < n_r; ++ir)
      for (int it = 0; it < n_th; ++it) {
        const int a = id(iz, ir, it);
        if (a < 0) continue;
        link(a, id(iz, ir, (it + 1) % n_th));
        if (ir + 1 < n_r) link(a, id(iz, ir + 1, it));
        if (iz + 1 < n_z) link(a, id(iz + 1, ir, it));
      }
  out.counts.scaffold_vertices = long(C.vertices.size());
  return out;
}

void place(ValveStructures& s, const Placement& p) {
  if (p.identity) return;
  for (auto* v : {&s.leaflets.vertices, &s.scaffold.vertices})
    for (Vec3& x : *v) x = p.R * x + p.t;
}

}  // namespace hv::valvegen
