#include "tools/valvemetrics/orifice_area.h"

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace hv::metrics {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vbi = CGAL::Triangulation_vertex_base_with_info_2<long, K>;
using Vb = CGAL::Alpha_shape_vertex_base_2<K, Vbi>;
using Fb = CGAL::Alpha_shape_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Delaunay>;
using Point = K::Point_2;

struct UnionFind {
  std::vector<long> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  long find(long a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  bool unite(long a, long b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

// Smallest alpha at which the faces with alpha_f <= alpha form one edge-connected region
// covering every vertex: faces are added in increasing alpha with a union-find.
double critical_alpha(AlphaShape& A, size_t n_vertices) {
  std::vector<AlphaShape::Face_handle> faces;
  for (auto f = A.finite_faces_begin(); f != A.finite_faces_end(); ++f) faces.push_back(f);
  if (faces.empty()) throw std::runtime_error("orifice area: all points collinear");
  std::unordered_map<const void*, long> id;
  for (size_t i = 0; i < faces.size(); ++i) id[&*faces[i]] = long(i);
  std::vector<size_t> order(faces.size());
  std::iota(order.begin(), order.end(), 0);
  // A degenerate (near-collinear) face may carry an infinite or NaN squared radius: it joins
  // last (NaN would break the ordering).
  std::vector<double> face_alpha(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    double a = CGAL::to_double(faces[i]->get_alpha());
    face_alpha[i] = std::isnan(a) ? std::numeric_limits<double>::infinity() : a;
  }
  auto alpha_of = [&](size_t i) { return face_alpha[i]; };
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return alpha_of(a) < alpha_of(b); });
  UnionFind uf(faces.size());
  std::vector<char> active(faces.size(), 0);
  std::unordered_map<long, int> covered;  // vertex info -> covered flag
  size_t components = 0, n_covered = 0;
  for (size_t r = 0; r < order.size();) {
    // Faces whose alphas agree to round-off enter together: the two triangles of a cyclic
    // quadrilateral have one circumradius, up to the last bits.
    double a = alpha_of(order[r]);
    const double a_group = a * (1 + 1e-9);
    for (bool first = true; r < order.size() && (first || alpha_of(order[r]) <= a_group);
         ++r, first = false) {
      a = alpha_of(order[r]);
      size_t i = order[r];
      active[i] = 1;
      ++components;
      for (int e = 0; e < 3; ++e) {
        auto nb = faces[i]->neighbor(e);
        if (A.is_infinite(nb)) continue;
        long j = id.at(&*nb);
        if (active[j] && uf.unite(long(i), j)) --components;
        long v = faces[i]->vertex(e)->info();
        if (!covered[v]) covered[v] = 1, ++n_covered;
      }
    }
    if (components == 1 && n_covered == n_vertices) return a;
  }
  throw std::runtime_error("orifice area: no alpha gives one region");
}

}  // namespace

double polygon_area_2d(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n];
    s += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(s);
}

OrificeArea orifice_area(const std::vector<Eigen::Vector2d>& xy) {
  OrificeArea out;
  std::vector<std::pair<Point, long>> inverted;
  inverted.reserve(xy.size());
  for (size_t i = 0; i < xy.size(); ++i) {
    double r2 = xy[i].squaredNorm();
    if (r2 < 1e-18) {
      ++out.skipped_on_axis;
      continue;
    }
    inverted.emplace_back(Point(xy[i].x() / r2, xy[i].y() / r2), long(i));  // w = x / |x|^2
  }
  if (inverted.size() < 3) throw std::runtime_error("orifice area: fewer than 3 usable points");
  // Layers that coincide in projection up to round-off would give sliver triangles whose
  // circumcentre is not computable: merge points closer than 1e-10 of the cloud's extent
  // (quantized coordinates; the first index is kept), as the triangulation merges exact ones.
  {
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const auto& [p, i] : inverted) {
      lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x());
      lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
    }
    const double q = 1e-10 * std::max({hi_x - lo_x, hi_y - lo_y, 1e-300});
    std::map<std::pair<long long, long long>, bool> seen;
    std::vector<std::pair<Point, long>> unique;
    for (const auto& pi : inverted) {
      auto key = std::make_pair((long long)std::llround((pi.first.x() - lo_x) / q),
                                (long long)std::llround((pi.first.y() - lo_y) / q));
      if (seen.emplace(key, true).second) unique.push_back(pi);
    }
    out.merged_duplicates = inverted.size() - unique.size();
    inverted.swap(unique);
  }
  Delaunay dt;
  dt.insert(inverted.begin(), inverted.end());
  AlphaShape A(dt, 0, AlphaShape::REGULARIZED);  // takes over dt's triangulation
  size_t n_vertices = A.number_of_vertices();    // duplicates are merged by the triangulation
  out.alpha = critical_alpha(A, n_vertices);
  A.set_alpha(AlphaShape::FT(out.alpha));

  // Directed boundary edges with the interior on the left: for an interior face f and its
  // edge opposite vertex e, the face's CCW order runs vertex(ccw(e)) -> vertex(cw(e)).
  std::multimap<long, long> next;  // source info -> target info
  std::map<long, Point> where;
  for (auto f = A.finite_faces_begin(); f != A.finite_faces_end(); ++f) {
    if (A.classify(f) != AlphaShape::INTERIOR) continue;
    for (int e = 0; e < 3; ++e) {
      auto nb = f->neighbor(e);
      if (!A.is_infinite(nb) && A.classify(nb) == AlphaShape::INTERIOR) continue;
      auto s = f->vertex(AlphaShape::ccw(e)), t = f->vertex(AlphaShape::cw(e));
      next.emplace(s->info(), t->info());
      where[s->info()] = s->point();
    }
  }
  // Chain into closed loops; keep those of positive signed area (outer loops in the inverted
  // plane; holes come out clockwise).
  while (!next.empty()) {
    auto it = next.begin();
    long start = it->first;
    std::vector<long> loop{start};
    long cur = it->second;
    next.erase(it);
    while (cur != start) {
      loop.push_back(cur);
      auto jt = next.find(cur);
      if (jt == next.end()) throw std::runtime_error("orifice area: open boundary chain");
      cur = jt->second;
      next.erase(jt);
    }
    double signed2 = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
      const Point& a = where[loop[i]];
      const Point& b = where[loop[(i + 1) % loop.size()]];
      signed2 += a.x() * b.y() - b.x() * a.y();
    }
    if (signed2 <= 0) continue;
    std::vector<Eigen::Vector2d> original;
    for (long i : loop) original.push_back(xy[size_t(i)]);
    out.area_cm2 += polygon_area_2d(original);
    out.boundary_points.insert(out.boundary_points.end(), loop.begin(), loop.end());
    ++out.loops;
  }
  return out;
}

}  // namespace hv::metrics
