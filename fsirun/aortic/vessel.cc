#include "fsirun/aortic/vessel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>

#include "common/errors.h"
#include "common/geometry.h"
#include "common/params.h"
#include "common/structure_io.h"
#include "fsirun/aortic/side_of_mesh_mask.h"

namespace hv::fsi::aortic {

namespace fs = std::filesystem;

namespace {

std::string resolve(const std::string& dir, const std::string& f) {
  if (f.empty() || fs::path(f).is_absolute()) return f;
  return (fs::path(dir) / f).lexically_normal().string();
}

}  // namespace

VesselParams VesselParams::from_params(hv::ParamMap& m) {
  VesselParams p;
  p.manifest = resolve(m.file_dir(), m.string("manifest"));
  p.manifest_key = m.where("manifest");
  p.wall = m.choice("wall", p.wall, {"damping", "targets"});
  // The damping wall needs the unshrunk lumen (the flood fill's lumen is 1-2 cells short of the
  // surface, which froze the leaflets' base and held a leaflet open in the demo).
  p.mask = m.choice("mask", p.wall == "damping" ? "side_of_mesh" : "flood_fill",
                    {"flood_fill", "side_of_mesh", "none"});
  p.damp_outside = m.boolean("damp_outside", p.damp_outside);
  p.outside_kappa_factor =
      m.number("outside_kappa_factor", p.wall == "damping" ? 1000.0 : 1.0, Range::positive());
  if (auto t = m.optional_map("targets")) {
    p.target_layers = int(t->integer("layers", p.target_layers, Range::closed(1, 8)));
    p.target_layer_spacing_cm =
        t->number("layer_spacing_cm", p.target_layer_spacing_cm, Range::positive());
    p.target_kappa = t->number("kappa_dyn_per_cm", p.target_kappa, Range::non_negative());
    p.target_eta = t->number("eta_dyn_s_per_cm", p.target_eta, Range::non_negative());
    t->done();
  }
  if (p.damp_outside && p.mask == "none") m.fail("damp_outside", "needs a mask (mask: flood_fill)");
  return p;
}

bool RingOpening::contains(double a, double b) const { return point_in_polygon_2d(a, b, polygon); }

RingOpening ring_opening(const std::vector<Vector3d>& ring, const MacGrid& g,
                         const std::string& label) {
  if (ring.size() < 3) throw InputError(label + ": a ring needs at least 3 points");
  Vector3d lo = ring[0], hi = ring[0];
  for (const auto& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  int axis = -1;
  for (int d = 0; d < 3; ++d)
    if (hi[d] - lo[d] <= 1e-2 && (axis < 0 || hi[d] - lo[d] < hi[axis] - lo[axis])) axis = d;
  if (axis < 0)
    throw InputError(label + ": ring points do not share one coordinate (within 1e-2 cm)");
  RingOpening o;
  o.axis = axis;
  const double c = 0.5 * (lo[axis] + hi[axis]);
  const double box_lo = g.lo[axis], box_hi = g.hi()[axis];
  o.side = std::abs(c - box_hi) <= std::abs(c - box_lo) ? 1 : 0;
  o.offset_cm = c - (o.side ? box_hi : box_lo);
  if (std::abs(o.offset_cm) > g.h)
    throw InputError(label + ": ring lies " + std::to_string(o.offset_cm) +
                     " cm from the nearest box face (" + (o.side ? "+" : "-") + "xyz"[axis] +
                     "); it must lie on a face (within one cell)");
  const int t0 = axis == 0 ? 1 : 0, t1 = axis == 2 ? 1 : 2;  // increasing order
  for (const auto& p : ring) o.polygon.push_back({p[t0], p[t1]});
  o.centroid = centroid(ring);
  o.area_cm2 = polygon_area(ring);
  return o;
}

bool LatticeMask::outside_at(const Vector3d& x) const {
  int idx[3];
  for (int d = 0; d < 3; ++d) {
    const double q = (x[d] - lo[d]) / dx;
    idx[d] = int(nearest ? std::floor(q + 0.5) : std::floor(q));
    if (idx[d] < 0 || idx[d] >= n[d]) return true;
  }
  return outside[index(idx[0], idx[1], idx[2])] != 0;
}

long LatticeMask::count_outside() const {
  return long(std::count(outside.begin(), outside.end(), 1));
}

LatticeMask flood_fill_mask(const TriangleMesh& wall, const Vector3d& seed, const MacGrid& g) {
  LatticeMask m;
  m.dx = g.h;
  const auto hi = g.hi();
  for (int d = 0; d < 3; ++d) {
    m.lo[d] = g.lo[d];
    m.n[d] = int((hi[d] - g.lo[d]) / g.h + 1e-9) + 1;
  }
  const size_t total = size_t(m.n[0]) * m.n[1] * m.n[2];
  m.marked.assign(total, 0);
  // 1. mark the 8 corner nodes of every lattice cell holding a surface sample; triangles
  //    sampled on a barycentric grid with spacing <= dx/2
  auto mark = [&](const Vector3d& p) {
    int c[3];
    for (int d = 0; d < 3; ++d) {
      c[d] = int(std::floor((p[d] - m.lo[d]) / m.dx));
      if (c[d] < -1 || c[d] > m.n[d] - 1) return;  // off the lattice
    }
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          if (i >= 0 && j >= 0 && k >= 0 && i < m.n[0] && j < m.n[1] && k < m.n[2])
            m.marked[m.index(i, j, k)] = 1;
        }
  };
  for (const auto& t : wall.triangles) {
    const Vector3d &a = wall.vertices[t[0]], &b = wall.vertices[t[1]], &c = wall.vertices[t[2]];
    const double e = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const int s = std::max(1, int(std::ceil(e / (0.5 * m.dx))));
    for (int i = 0; i <= s; ++i)
      for (int j = 0; i + j <= s; ++j)
        mark(a + (double(i) / s) * (b - a) + (double(j) / s) * (c - a));
  }
  // 2. 26-connected flood fill of unmarked nodes from the seed
  int sd[3];
  for (int d = 0; d < 3; ++d)
    sd[d] = std::clamp(int(std::floor((seed[d] - m.lo[d]) / m.dx)), 0, m.n[d] - 1);
  const size_t s0 = m.index(sd[0], sd[1], sd[2]);
  if (m.marked[s0])
    throw InputError(
        "vessel: the flood-fill seed (outlet ring centroid) lies on the marked wall shell");
  std::vector<uint8_t> reached(total, 0);
  std::deque<size_t> q{s0};
  reached[s0] = 1;
  while (!q.empty()) {
    const size_t id = q.front();
    q.pop_front();
    const int i = int(id % m.n[0]), j = int((id / m.n[0]) % m.n[1]),
              k = int(id / (size_t(m.n[0]) * m.n[1]));
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj, c = k + dk;
          if (a < 0 || b < 0 || c < 0 || a >= m.n[0] || b >= m.n[1] || c >= m.n[2]) continue;
          const size_t nb = m.index(a, b, c);
          if (reached[nb] || m.marked[nb]) continue;
          reached[nb] = 1;
          q.push_back(nb);
        }
  }
  // 3. unreached nodes (the shell included) are outside
  m.outside.resize(total);
  for (size_t i = 0; i < total; ++i) m.outside[i] = reached[i] ? 0 : 1;
  return m;
}

std::vector<uint8_t> lumen_cells(const LatticeMask& m, const MacGrid& g) {
  std::vector<uint8_t> l(g.n_cells(), 1);
  if (m.outside.empty()) return l;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        l[g.cell_index(i, j, k)] = m.outside_at(g.cell_centre(i, j, k)) ? 0 : 1;
  return l;
}

hv::Structure wall_targets(const TriangleMesh& wall, const VesselParams& p,
                           const std::string& name) {
  // area-weighted vertex normals (the triangles are oriented outward)
  std::vector<Vector3d> nrm(wall.vertices.size(), Vector3d::Zero());
  for (const auto& t : wall.triangles) {
    const Vector3d a = wall.vertices[t[1]] - wall.vertices[t[0]],
                   b = wall.vertices[t[2]] - wall.vertices[t[0]];
    const Vector3d n2 = a.cross(b);  // |n2| = 2 area
    for (int c = 0; c < 3; ++c) nrm[t[c]] += n2;
  }
  hv::Structure s;
  s.name = name;
  for (int layer = 0; layer < p.target_layers; ++layer)
    for (size_t i = 0; i < wall.vertices.size(); ++i) {
      const double len = nrm[i].norm();
      const Vector3d n = len > 0 ? Vector3d(nrm[i] / len) : Vector3d::Zero();
      s.vertices.push_back(wall.vertices[i] + layer * p.target_layer_spacing_cm * n);
      s.targets.push_back({int(s.vertices.size() - 1), p.target_kappa, p.target_eta});
    }
  return s;
}

Vessel load_vessel(const VesselParams& p, const MacGrid& g) {
  Vessel v;
  hv::require_file(p.manifest_key.empty() ? "vessel.manifest" : p.manifest_key, p.manifest);
  v.manifest = read_vessel_manifest(p.manifest);
  v.wall = read_surface(v.manifest.surface);
  if (v.manifest.units == "mm")
    for (auto& x : v.wall.vertices) x *= 0.1;
  v.inlet_ring = read_vertex_file(v.manifest.inlet_ring);
  v.outlet_ring = read_vertex_file(v.manifest.outlet_ring);
  v.inlet = ring_opening(v.inlet_ring, g, v.manifest.inlet_ring);
  v.outlet = ring_opening(v.outlet_ring, g, v.manifest.outlet_ring);
  if (p.mask == "flood_fill") {
    const auto t0 = std::chrono::steady_clock::now();
    v.mask = flood_fill_mask(v.wall, v.outlet.centroid, g);
    v.mask_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } else if (p.mask == "side_of_mesh") {
    if (v.manifest.capped_surface.empty())
      throw InputError(p.manifest +
                       ": mask side_of_mesh needs capped_surface in the vessel manifest");
    TriangleMesh capped = read_surface(v.manifest.capped_surface);
    if (v.manifest.units == "mm")
      for (auto& x : capped.vertices) x *= 0.1;
    const auto t0 = std::chrono::steady_clock::now();
    v.mask = side_of_mesh_mask(capped, g, v.manifest.capped_surface);
    v.mask_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return v;
}

}  // namespace hv::fsi::aortic
