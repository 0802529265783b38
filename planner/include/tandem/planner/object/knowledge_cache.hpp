#pragma once
// An on-disk cache of ObjectKnowledge (Pandey et al. 2012, §III-A: grasps and
// placements are computed "once per object" and stored). One file per key in
// a directory the caller chooses; the key hashes the mesh bytes, the centre
// of mass, every computation parameter and the file format version, so a
// change to any of them reads as a miss. A file is never trusted: magic,
// version, key, length and checksum are all checked, and anything off is
// recomputed and overwritten. Failing to write is reported, never thrown.
#include <tandem/planner/object/object_knowledge.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace tandem::planner {

/// Bumped whenever the payload layout or what the computation means changes.
inline constexpr std::uint32_t kKnowledgeCacheFormatVersion = 2;  // 2: fingertip grasps, grasp depth

struct KnowledgeCacheOptions {
  /// Where the cache files live; created on first write. Empty disables.
  std::string directory;
  bool enabled{true};
};

/// The directory the CLI uses: $TANDEM_CACHE_DIR if set and non-empty, else
/// $XDG_CACHE_HOME/tandem, else $HOME/.cache/tandem; empty if none of these
/// is set. Reads the environment: call it at the edge (the CLI), never inside
/// an algorithm.
[[nodiscard]] std::string defaultCacheDirectory();

enum class CacheStatus {
  hit,                 ///< read from a valid file
  miss,                ///< no file: computed and written
  recomputed_corrupt,  ///< a file existed but was stale, corrupt, truncated or another version: recomputed, overwritten
  disabled,            ///< the cache is off: computed, nothing read or written
  write_failed,        ///< computed, but the file could not be written (see detail)
};

[[nodiscard]] const char* toString(CacheStatus status);

/// What one getOrCompute did. Timings in ms (wall clock).
struct CacheOutcome {
  CacheStatus status{CacheStatus::disabled};
  std::uint64_t key{0};
  std::string path;        ///< the cache file, empty when disabled
  std::string detail;      ///< why a file was rejected or could not be written; empty otherwise
  double read_ms{0.0};     ///< reading and validating the file
  double compute_ms{0.0};  ///< computeObjectKnowledge; 0 on a hit
  double write_ms{0.0};    ///< serialising and writing
};

/// The cache key: a 64-bit FNV-1a hash of the format version, the mesh's
/// vertex and triangle bytes, `com` (object frame, m) and every field of
/// `params`. Exact bytes: any change to any number changes the key (up to
/// hash collisions).
[[nodiscard]] std::uint64_t knowledgeKey(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com,
                                         const KnowledgeParams& params);

/// What parseKnowledgeFile read: the knowledge, or why the bytes are not a
/// valid file.
struct KnowledgeFileRead {
  std::optional<ObjectKnowledge> knowledge;  ///< set for a complete, intact file of this version and key
  std::string why_not;                       ///< the first problem found ("checksum mismatch"); empty when read

  [[nodiscard]] bool ok() const { return knowledge.has_value(); }
};

/// The on-disk bytes of `k` under `key` (magic, version, key, payload length,
/// payload, checksum), and back. parseKnowledgeFile reads the knowledge only
/// from a complete, intact file of this version and this key.
[[nodiscard]] std::string serializeKnowledge(std::uint64_t key, const ObjectKnowledge& k);
[[nodiscard]] KnowledgeFileRead parseKnowledgeFile(const std::string& bytes, std::uint64_t key);

/// Holds no state but its options: safe to use from several threads and
/// processes at once (writes go to a unique temporary file, then rename).
class KnowledgeCache {
 public:
  explicit KnowledgeCache(KnowledgeCacheOptions options);

  /// The object's knowledge, from the cache file when it is valid, else
  /// computed (computeObjectKnowledge) and stored. `outcome` (may be null)
  /// receives what happened. Throws only what computeObjectKnowledge throws
  /// (std::invalid_argument for an object without a mesh or bad options).
  [[nodiscard]] ObjectKnowledge getOrCompute(const twin::ObjectSpec& object, const KnowledgeParams& params,
                                             CacheOutcome* outcome = nullptr) const;
  [[nodiscard]] ObjectKnowledge getOrCompute(const twin::ObjectSpec& object, const GripperGeometry& gripper,
                                             const GraspOptions& grasps, const StablePlacementOptions& placements,
                                             CacheOutcome* outcome = nullptr) const;

  /// The file for `key`: directory/<16 hex digits>.tok
  [[nodiscard]] std::string pathFor(std::uint64_t key) const;
  [[nodiscard]] const KnowledgeCacheOptions& options() const { return options_; }

 private:
  KnowledgeCacheOptions options_;
};

}  // namespace tandem::planner
