#include "common/surface_mesh.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <map>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace hv {

TriangleMesh read_surface(const std::string& path) {
  Assimp::Importer imp;
  // Drop normals etc. first: STL carries one normal per facet, and JoinIdenticalVertices
  // would keep a corner per facet normal.
  imp.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS |
                                                     aiComponent_TANGENTS_AND_BITANGENTS |
                                                     aiComponent_COLORS | aiComponent_TEXCOORDS);
  const aiScene* sc =
      imp.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate |
                             aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!sc) throw InputError(path + ": cannot read surface (" + imp.GetErrorString() + ")");
  TriangleMesh m;
  for (unsigned k = 0; k < sc->mNumMeshes; ++k) {
    const aiMesh* am = sc->mMeshes[k];
    const int base = int(m.vertices.size());
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
      const auto& v = am->mVertices[i];
      m.vertices.emplace_back(v.x, v.y, v.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      m.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                             base + int(face.mIndices[2])});
    }
  }
  if (m.triangles.empty()) throw InputError(path + ": surface has no triangles");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) throw InputError(path + ": surface has a non-finite vertex");
  return m;
}

void write_stl(const std::string& path, const TriangleMesh& mesh) {
  // A one-mesh scene; aiScene's destructor frees what is allocated here.
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  scene.mMeshes = new aiMesh* [1] { new aiMesh() };
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  aiMesh* am = scene.mMeshes[0];
  am->mMaterialIndex = 0;
  am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  am->mNumVertices = unsigned(mesh.vertices.size());
  am->mVertices = new aiVector3D[am->mNumVertices];
  for (unsigned i = 0; i < am->mNumVertices; ++i) {
    const auto& v = mesh.vertices[i];
    am->mVertices[i] = aiVector3D(ai_real(v.x()), ai_real(v.y()), ai_real(v.z()));
  }
  am->mNumFaces = unsigned(mesh.triangles.size());
  am->mFaces = new aiFace[am->mNumFaces];
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    am->mFaces[f].mNumIndices = 3;
    am->mFaces[f].mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c) am->mFaces[f].mIndices[c] = unsigned(mesh.triangles[f][c]);
  }
  Assimp::Exporter ex;
  const aiExportDataBlob* blob = ex.ExportToBlob(&scene, "stlb");
  if (!blob)
    throw std::runtime_error("cannot export STL " + path + " (" + ex.GetErrorString() + ")");
  write_file_atomic(path, std::string(static_cast<const char*>(blob->data), blob->size));
}

MeshEdges analyse_edges(const TriangleMesh& mesh) {
  // directed edge (a, b) -> count; undirected use = count(a,b) + count(b,a)
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++directed[{t[c], t[(c + 1) % 3]}];
  MeshEdges e;
  std::map<int, int> next;  // boundary: a -> b
  for (const auto& [ab, n] : directed) {
    const auto rev = directed.find({ab.second, ab.first});
    const int m = rev == directed.end() ? 0 : rev->second;
    if (n > 1) e.consistently_oriented = false;
    if (ab.first > ab.second && m > 0) continue;  // count the pair once, from its smaller end
    const int uses = n + m;
    if (uses == 1) {
      ++e.boundary_edges;
      next[ab.first] = ab.second;
    } else if (uses == 2) {
      ++e.interior_edges;
      if (n != 1 || m != 1) e.consistently_oriented = false;
    } else {
      ++e.nonmanifold;
    }
  }
  while (!next.empty()) {
    std::vector<int> loop;
    int start = next.begin()->first, v = start;
    while (true) {
      auto it = next.find(v);
      if (it == next.end()) break;
      loop.push_back(v);
      v = it->second;
      next.erase(it);
      if (v == start) break;
    }
    e.boundary_loops.push_back(std::move(loop));
  }
  return e;
}

}  // namespace hv
