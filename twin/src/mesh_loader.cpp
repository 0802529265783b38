// loadMesh: any file assimp reads, merged into one triangle mesh in metres.
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <system_error>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

namespace tandem::twin {
namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4,  //
      m.b1, m.b2, m.b3, m.b4,     //
      m.c1, m.c2, m.c3, m.c4,     //
      m.d1, m.d2, m.d3, m.d4;
  return out;
}

// Appends the triangles of `mesh`, with its vertices mapped through
// T_file_node (the node's accumulated transform, so the result is in the
// file's root frame). Points and lines that survive triangulation are skipped.
void appendMesh(const aiMesh& mesh, const Eigen::Matrix4d& T_file_node, TriangleMesh& out) {
  const int base = static_cast<int>(out.vertices.size());
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D& v = mesh.mVertices[i];
    const Eigen::Vector4d p = T_file_node * Eigen::Vector4d(v.x, v.y, v.z, 1.0);
    out.vertices.emplace_back(p.head<3>());
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    bool in_range = true;
    for (int k = 0; k < 3; ++k) in_range = in_range && face.mIndices[k] < mesh.mNumVertices;
    if (!in_range) continue;  // a broken file must not index out of bounds
    const auto idx = [&](int k) { return base + static_cast<int>(face.mIndices[k]); };
    out.triangles.emplace_back(idx(0), idx(1), idx(2));
  }
}

void appendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& T_file_parent, TriangleMesh& out) {
  const Eigen::Matrix4d T_file_node = T_file_parent * toEigen(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const unsigned m = node.mMeshes[i];
    if (m < scene.mNumMeshes && scene.mMeshes[m] != nullptr) { appendMesh(*scene.mMeshes[m], T_file_node, out); }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (node.mChildren[c] != nullptr) appendNode(scene, *node.mChildren[c], T_file_node, out);
  }
}

// Drops vertices no triangle uses (points, lines), so bounds and hulls only
// see the surface.
TriangleMesh compacted(const TriangleMesh& mesh) {
  std::vector<int> remap(mesh.vertices.size(), -1);
  TriangleMesh out;
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3i nt;
    for (int k = 0; k < 3; ++k) {
      int& r = remap[static_cast<std::size_t>(t[k])];
      if (r < 0) {
        r = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[static_cast<std::size_t>(t[k])]);
      }
      nt[k] = r;
    }
    out.triangles.push_back(nt);
  }
  return out;
}

}  // namespace

TriangleMesh loadMesh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, 0, "", "mesh file not found or not a regular file");
  }
  Assimp::Importer importer;
  // Assimp turns Collada files to Y up by default. Robot meshes (URDF, Bullet,
  // ROS) are used in the file's own axes, so keep them; the <unit> scale to
  // metres is still applied.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only positions matter. Dropping normals, UVs and colours first lets
  // JoinIdenticalVertices weld an STL's per-facet corners into shared vertices.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path, 0, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh raw;
  appendNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), raw);
  TriangleMesh mesh = compacted(raw);
  if (mesh.empty()) throw InputError(path, 0, "", "mesh file holds no triangles");
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(path, 0, "", "mesh has a non-finite vertex coordinate");
  }
  return mesh;
}

}  // namespace tandem::twin
