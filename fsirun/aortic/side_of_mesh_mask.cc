#include "fsirun/aortic/side_of_mesh_mask.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>

#include "common/errors.h"

namespace hv::fsi::aortic {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

LatticeMask side_of_mesh_mask(const TriangleMesh& closed, const MacGrid& g,
                              const std::string& label) {
  const MeshEdges e = analyse_edges(closed);
  if (e.boundary_edges != 0 || e.nonmanifold != 0)
    throw InputError(label + ": side_of_mesh mask needs a closed surface (" +
                     std::to_string(e.boundary_edges) + " open edges; use the capped surface)");
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vid;
  vid.reserve(closed.vertices.size());
  for (const auto& v : closed.vertices)
    vid.push_back(mesh.add_vertex(K::Point_3(v.x(), v.y(), v.z())));
  for (const auto& t : closed.triangles)
    if (mesh.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == Mesh::null_face())
      throw InputError(label + ": surface is not an oriented 2-manifold");
  const CGAL::Side_of_triangle_mesh<Mesh, K> inside(mesh);

  LatticeMask m;
  m.dx = 0.5 * g.h;
  m.nearest = true;
  Eigen::Vector3d blo = closed.vertices[0], bhi = blo;
  for (const auto& v : closed.vertices) blo = blo.cwiseMin(v), bhi = bhi.cwiseMax(v);
  for (int d = 0; d < 3; ++d) {
    m.lo[d] = g.lo[d];
    m.n[d] = 2 * g.n[d] + 1;
  }
  m.outside.assign(size_t(m.n[0]) * m.n[1] * m.n[2], 1);
  // Side_of_triangle_mesh is const-callable; rows in parallel write disjoint entries
#pragma omp parallel for collapse(2) schedule(dynamic)
  for (int k = 0; k < m.n[2]; ++k)
    for (int j = 0; j < m.n[1]; ++j) {
      const double y = m.lo[1] + j * m.dx, z = m.lo[2] + k * m.dx;
      if (y < blo.y() || y > bhi.y() || z < blo.z() || z > bhi.z()) continue;
      for (int i = 0; i < m.n[0]; ++i) {
        const double x = m.lo[0] + i * m.dx;
        if (x < blo.x() || x > bhi.x()) continue;
        if (inside(K::Point_3(x, y, z)) != CGAL::ON_UNBOUNDED_SIDE) m.outside[m.index(i, j, k)] = 0;
      }
    }
  return m;
}

}  // namespace hv::fsi::aortic
