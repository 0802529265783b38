#include "gpu_mesh.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace tandem::twin {

namespace {

// The faces of a closed, consistently wound mesh that no outside viewer can
// see (see GpuMesh::cullable). Closed and consistent: every directed edge
// (a, b) occurs once and its reverse (b, a) once. Outward or inward: the sign
// of the enclosed volume, sum of a·(b × c) / 6 over the triangles.
GLenum hiddenFaces(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edges;  // (a << 32 | b) -> uses
  edges.reserve(mesh.triangles.size() * 3);
  double volume6 = 0.0;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return 0;
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint64_t>(t[k]), b = static_cast<std::uint64_t>(t[(k + 1) % 3]);
      if (++edges[(a << 32) | b] > 1) return 0;
    }
    volume6 += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  for (const auto& [edge, uses] : edges) {
    const std::uint64_t reverse = (edge << 32) | (edge >> 32);
    if (edges.find(reverse) == edges.end()) return 0;
  }
  // A flat closed sheet (both sides drawn) encloses no volume; its rounding
  // residue may have either sign, so anything below a billionth of the
  // cube of the bounding box's diagonal (1e-9) is treated as flat and never culled.
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const double diagonal = box.sizes().norm();
  if (!std::isfinite(volume6) || !(std::abs(volume6) > 6e-9 * diagonal * diagonal * diagonal)) return 0;
  return volume6 > 0.0 ? GL_BACK : GL_FRONT;
}

void freeGpuMesh(GpuMesh& m) {
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  glDeleteBuffers(1, &m.positions_vbo);
  glDeleteBuffers(1, &m.indices_ebo);
  glDeleteVertexArrays(1, &m.indexed_vao);
}

}  // namespace

const GpuMesh* GpuMeshCache::upload(const MeshPtr& mesh) {
  if (!mesh || mesh->empty()) return nullptr;
  auto it = meshes_.find(mesh.get());
  if (it != meshes_.end()) {
    if (!it->second.source.expired()) return &it->second;  // live object: same mesh
    freeGpuMesh(it->second);                               // a new mesh at a freed address
    meshes_.erase(it);
  }
  evictExpired();

  std::vector<float> data;  // x y z nx ny nz per vertex
  data.reserve(mesh->triangles.size() * 18);
  const auto n = static_cast<int>(mesh->vertices.size());
  for (const auto& t : mesh->triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
      throw std::invalid_argument("Renderer: mesh triangle index out of range");
    }
    const Eigen::Vector3d& a = mesh->vertices[t[0]];
    const Eigen::Vector3d& b = mesh->vertices[t[1]];
    const Eigen::Vector3d& c = mesh->vertices[t[2]];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    const double len = normal.norm();
    normal = len > 0.0 ? Eigen::Vector3d(normal / len) : Eigen::Vector3d::UnitZ();
    for (const Eigen::Vector3d* v : {&a, &b, &c}) {
      for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>((*v)[k]));
      for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(normal[k]));
    }
  }
  GpuMesh gpu;
  gpu.source = mesh;
  gpu.bounds = mesh->bounds();
  gpu.cullable = hiddenFaces(*mesh);
  gpu.vertex_count = static_cast<GLsizei>(mesh->triangles.size() * 3);
  glGenVertexArrays(1, &gpu.vao);
  glGenBuffers(1, &gpu.vbo);
  glBindVertexArray(gpu.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  constexpr GLsizei stride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);

  std::vector<float> positions;
  positions.reserve(mesh->vertices.size() * 3);
  for (const Eigen::Vector3d& v : mesh->vertices) {
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
  }
  std::vector<GLuint> indices;
  indices.reserve(mesh->triangles.size() * 3);
  for (const auto& t : mesh->triangles) {
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<GLuint>(t[k]));
  }
  gpu.index_count = static_cast<GLsizei>(indices.size());
  glGenVertexArrays(1, &gpu.indexed_vao);
  glGenBuffers(1, &gpu.positions_vbo);
  glGenBuffers(1, &gpu.indices_ebo);
  glBindVertexArray(gpu.indexed_vao);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.positions_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices_ebo);  // recorded in the VAO
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  checkGl("uploading a mesh");
  return &meshes_.emplace(mesh.get(), std::move(gpu)).first->second;
}

void GpuMeshCache::clear() {
  for (auto& [key, m] : meshes_) freeGpuMesh(m);
  meshes_.clear();
}

void GpuMeshCache::evictExpired() {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if (it->second.source.expired()) {
      freeGpuMesh(it->second);
      it = meshes_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace tandem::twin
