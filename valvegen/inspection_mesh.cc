#include "valvegen/inspection_mesh.h"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"
#include "common/vtk_xml.h"

namespace hv::valvegen {

std::vector<std::string> parse_export_formats(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string f;
  while (std::getline(ss, f, ',')) {
    if (f.empty()) continue;
    if (f != "stl" && f != "ply" && f != "obj")
      throw InputError("command line: --export: unknown format '" + f +
                       "' (expected stl, ply, obj)");
    out.push_back(f);
  }
  return out;
}

namespace {
// Quads of every layer, as vertex indices into the leaflet structure.
std::vector<std::array<long, 4>> grid_quads(const ValveMesh& m, const ValveStructures& s,
                                            int layers) {
  std::vector<std::array<long, 4>> q;
  for (int c = 0; c < layers; ++c) {
    const long off = s.counts.layer_offset[c];
    for (int k = 0; k + 1 < m.k_max(); ++k)
      for (int j = 0; j < m.j_max(); ++j) {
        const int jn = m.j_next(j);
        q.push_back({off + m.node(j, k), off + m.node(jn, k), off + m.node(jn, k + 1),
                     off + m.node(j, k + 1)});
      }
  }
  return q;
}
}  // namespace

void write_leaflet_vtp(const std::string& path, const ValveMesh& m, const ValveStructures& s,
                       int layers) {
  vtk::PolyData pd;
  const int np = m.n_nodes();
  std::vector<long> local(s.leaflets.vertices.size(), -1);
  for (int c = 0; c < layers; ++c)
    for (int n = 0; n < np; ++n) {
      local[s.counts.layer_offset[c] + n] = long(pd.points.size());
      pd.points.push_back(s.leaflets.vertices[s.counts.layer_offset[c] + n]);
    }
  for (const auto& q : grid_quads(m, s, layers))
    pd.polys.push_back({local[q[0]], local[q[1]], local[q[2]], local[q[3]]});
  pd.point_data.push_back({"stretch_circ", 1, s.stretch_circ});
  pd.point_data.push_back({"stretch_rad", 1, s.stretch_rad});
  pd.point_data.push_back({"tension_circ_dyn", 1, s.tension_circ});
  pd.point_data.push_back({"tension_rad_dyn", 1, s.tension_rad});
  std::vector<double> layer(pd.points.size());
  for (size_t i = 0; i < layer.size(); ++i) layer[i] = double(i / np);
  pd.point_data.push_back({"layer", 1, layer});
  vtk::write_vtp(path, pd);
}

long export_leaflet_mesh(const std::string& path, const std::string& format, const ValveMesh& m,
                         const ValveStructures& s, int layers) {
  const auto quads = grid_quads(m, s, layers);
  const int np = m.n_nodes();
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  aiMesh* mesh = new aiMesh();
  scene.mMeshes = new aiMesh* [1] { mesh };
  scene.mNumMeshes = 1;
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = unsigned(layers * np);
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  std::vector<long> local(s.leaflets.vertices.size(), -1);
  unsigned v = 0;
  for (int c = 0; c < layers; ++c)
    for (int n = 0; n < np; ++n) {
      const Vec3& x = s.leaflets.vertices[s.counts.layer_offset[c] + n];
      local[s.counts.layer_offset[c] + n] = v;
      mesh->mVertices[v++] = aiVector3D(ai_real(x.x()), ai_real(x.y()), ai_real(x.z()));
    }
  mesh->mNumFaces = unsigned(2 * quads.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  unsigned f = 0;
  for (const auto& q : quads)
    for (const auto& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      aiFace& face = mesh->mFaces[f++];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int i = 0; i < 3; ++i) face.mIndices[i] = unsigned(local[q[tri[i]]]);
    }
  Assimp::Exporter ex;
  if (ex.Export(&scene, format, path) != aiReturn_SUCCESS)
    throw std::runtime_error("assimp export " + format + " to " + path + ": " +
                             ex.GetErrorString());
  return long(mesh->mNumFaces);
}

}  // namespace hv::valvegen
