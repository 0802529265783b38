#pragma once
// Triangle meshes copied to the GPU, once per mesh, and freed once nobody
// holds the mesh any more. Private to the twin library.
#include <tandem/twin/mesh.hpp>

#include "gl_check.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <unordered_map>

namespace tandem::twin {

/// Per-vertex position and face normal (item frame): the triangles are
/// un-indexed so each face shades flat. The id counts use a second, indexed
/// copy of the positions alone: each shared vertex is transformed once.
struct GpuMesh {
  std::weak_ptr<const TriangleMesh> source;  // expired => the address may be reused
  GLuint vao{0};
  GLuint vbo{0};
  GLsizei vertex_count{0};
  GLuint indexed_vao{0};
  GLuint positions_vbo{0};
  GLuint indices_ebo{0};
  GLsizei index_count{0};
  Eigen::AlignedBox3d bounds;  // item frame, m
  // Which faces countIds() may cull: GL_BACK for a closed mesh wound
  // counter-clockwise seen from outside, GL_FRONT for one wound the other
  // way, 0 (never cull) for open, non-manifold or inconsistently wound ones.
  GLenum cullable{0};
};

/// The GPU copies of the meshes a renderer has drawn, keyed by address. Its
/// GL objects live in the renderer's context: that context must be current
/// for every call, and clear() must run before it is destroyed.
class GpuMeshCache {
 public:
  /// The GPU copy of `mesh`, uploaded on first use; nullptr for a null or
  /// empty mesh. Valid until the next call. Throws std::invalid_argument for
  /// a triangle index out of range, std::runtime_error for a GL error.
  const GpuMesh* upload(const MeshPtr& mesh);
  /// Frees every GPU copy.
  void clear();

 private:
  // Frees the GPU copies of meshes nobody holds any more.
  void evictExpired();

  std::unordered_map<const TriangleMesh*, GpuMesh> meshes_;
};

}  // namespace tandem::twin
