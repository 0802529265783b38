#include <tandem/planner/object/knowledge_cache.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <type_traits>

namespace tandem::planner {

namespace {

// File layout (native byte order; the cache is per machine):
//   8 bytes magic | u32 version | u64 key | u64 payload length | payload | u64 checksum
// The checksum is FNV-1a over every byte before it.
constexpr char kMagic[8] = {'T', 'N', 'D', 'M', 'K', 'N', 'O', 'W'};
constexpr std::size_t kHeaderSize = sizeof kMagic + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);
constexpr std::size_t kChecksumSize = sizeof(std::uint64_t);

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = kFnvOffset) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= kFnvPrime;
  }
  return h;
}

template <class T>
struct IsStdVector : std::false_type {};
template <class T, class A>
struct IsStdVector<std::vector<T, A>> : std::true_type {};

template <class T>
concept EigenFixed = std::is_base_of_v<Eigen::MatrixBase<T>, T> &&(T::SizeAtCompileTime > 0);

// The three visitors below share one dispatch: scalars as bytes, enums as
// their underlying integer, quaternions as (x, y, z, w), fixed-size Eigen
// matrices coefficient by coefficient, poses as their 4×4 matrix,
// vectors as a u64 count then the elements, and structs through forEachField.

/// Visits every scalar reached and hands its exact bytes to `sink(p, n)`.
template <class Sink>
struct ByteVisitor {
  Sink sink;

  template <class T>
  void operator()(const T& x) {
    if constexpr (std::is_arithmetic_v<T>) {
      sink(&x, sizeof x);
    } else if constexpr (std::is_enum_v<T>) {
      (*this)(static_cast<std::underlying_type_t<T>>(x));
    } else if constexpr (std::is_same_v<T, Eigen::Quaterniond>) {
      (*this)(x.coeffs());
    } else if constexpr (std::is_same_v<T, twin::Pose>) {
      (*this)(x.matrix());
    } else if constexpr (EigenFixed<T>) {
      for (Eigen::Index i = 0; i < x.size(); ++i) (*this)(x.data()[i]);
    } else if constexpr (IsStdVector<T>::value) {
      (*this)(static_cast<std::uint64_t>(x.size()));
      for (const auto& e : x) (*this)(e);
    } else {
      forEachField(*this, x);
    }
  }
};

struct HashSink {
  std::uint64_t h{kFnvOffset};
  void operator()(const void* p, std::size_t n) { h = fnv1a(static_cast<const char*>(p), n, h); }
};

struct AppendSink {
  std::string& out;
  void operator()(const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
};

/// Hashes the exact bytes of every scalar reached.
using Hasher = ByteVisitor<HashSink>;
/// Appends every scalar's bytes to a string.
using Writer = ByteVisitor<AppendSink>;

/// Reads back what Writer wrote. Never reads past `end`: on running out, or
/// on an implausible count, `ok` turns false and the rest reads as zeros.
struct Reader {
  const char* p;
  const char* end;
  bool ok{true};

  template <class T>
  void operator()(T& x) {
    if constexpr (std::is_arithmetic_v<T>) {
      if (!ok || static_cast<std::size_t>(end - p) < sizeof x) {
        ok = false;
        x = T{};
        return;
      }
      std::memcpy(&x, p, sizeof x);
      p += sizeof x;
    } else if constexpr (std::is_enum_v<T>) {
      std::underlying_type_t<T> u{};
      (*this)(u);
      x = static_cast<T>(u);
    } else if constexpr (std::is_same_v<T, Eigen::Quaterniond>) {
      Eigen::Vector4d c;
      (*this)(c);
      x.coeffs() = c;
    } else if constexpr (std::is_same_v<T, twin::Pose>) {
      Eigen::Matrix4d m;
      (*this)(m);
      x.matrix() = m;
    } else if constexpr (EigenFixed<T>) {
      for (Eigen::Index i = 0; i < x.size(); ++i) (*this)(x.data()[i]);
    } else if constexpr (IsStdVector<T>::value) {
      std::uint64_t n = 0;
      (*this)(n);
      // Every element takes at least one byte: a larger count is corrupt,
      // and must not allocate.
      if (!ok || n > static_cast<std::uint64_t>(end - p)) {
        ok = false;
        x.clear();
        return;
      }
      x.resize(static_cast<std::size_t>(n));
      for (auto& e : x) (*this)(e);
    } else {
      forEachField(*this, x);
    }
  }
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// Writes `bytes` to `path` through a temporary file unique to this process
/// and thread, then renames it into place, so a reader never sees a partial
/// file and concurrent writers of one key do not interleave. Returns an
/// empty string on success, else what failed.
std::string writeAtomically(const std::string& path, const std::string& bytes) {
  std::ostringstream tmp_name;
  tmp_name << path << ".tmp." << ::getpid() << "." << std::hash<std::thread::id>{}(std::this_thread::get_id());
  const std::string tmp = tmp_name.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return tmp + ": cannot open for writing";
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      return tmp + ": write failed";
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return path + ": cannot move the finished file into place: " + why;
  }
  return {};
}

/// What a cache path held.
struct FileRead {
  enum class Kind { absent, valid, invalid } kind{Kind::absent};
  ObjectKnowledge knowledge;  ///< for valid
  std::string why;            ///< for invalid: the path and what is wrong with the file
};

FileRead readFile(const std::string& path, std::uint64_t key) {
  const auto invalid = [&](const std::string& what) {
    return FileRead{FileRead::Kind::invalid, {}, path + ": " + what};
  };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  std::ifstream in(path, std::ios::binary);
  if (!in) return invalid("cannot open for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return invalid("read failed");
  KnowledgeFileRead parsed = parseKnowledgeFile(bytes, key);
  if (!parsed.ok()) return invalid(parsed.why_not);
  return FileRead{FileRead::Kind::valid, std::move(*parsed.knowledge), ""};
}

}  // namespace

std::string defaultCacheDirectory() {
  const auto env = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
  };
  if (std::string d = env("TANDEM_CACHE_DIR"); !d.empty()) return d;
  if (std::string d = env("XDG_CACHE_HOME"); !d.empty()) return d + "/tandem";
  if (std::string d = env("HOME"); !d.empty()) return d + "/.cache/tandem";
  return {};
}

const char* toString(CacheStatus status) {
  switch (status) {
    case CacheStatus::hit: return "hit";
    case CacheStatus::miss: return "miss";
    case CacheStatus::recomputed_corrupt: return "recomputed_corrupt";
    case CacheStatus::disabled: return "disabled";
    case CacheStatus::write_failed: return "write_failed";
  }
  return "unknown";
}

std::uint64_t knowledgeKey(const twin::TriangleMesh& mesh, const Eigen::Vector3d& com, const KnowledgeParams& params) {
  Hasher h;
  h(kKnowledgeCacheFormatVersion);
  h(mesh.vertices);
  h(mesh.triangles);
  h(com);
  h(params);
  return h.sink.h;
}

std::string serializeKnowledge(std::uint64_t key, const ObjectKnowledge& k) {
  std::string payload;
  Writer pw{AppendSink{payload}};
  pw(k);
  std::string out;
  out.reserve(kHeaderSize + payload.size() + kChecksumSize);
  out.append(kMagic, sizeof kMagic);
  Writer w{AppendSink{out}};
  w(kKnowledgeCacheFormatVersion);
  w(key);
  w(static_cast<std::uint64_t>(payload.size()));
  out += payload;
  w(fnv1a(out.data(), out.size()));
  return out;
}

KnowledgeFileRead parseKnowledgeFile(const std::string& bytes, std::uint64_t key) {
  const auto fail = [](std::string why) { return KnowledgeFileRead{std::nullopt, std::move(why)}; };
  if (bytes.size() < kHeaderSize + kChecksumSize) {
    return fail("truncated (" + std::to_string(bytes.size()) + " bytes)");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) { return fail("not a tandem knowledge file (bad magic)"); }
  Reader header{bytes.data() + sizeof kMagic, bytes.data() + kHeaderSize};
  std::uint32_t version = 0;
  std::uint64_t file_key = 0, payload_size = 0;
  header(version);
  header(file_key);
  header(payload_size);
  if (version != kKnowledgeCacheFormatVersion) {
    return fail("format version " + std::to_string(version) + ", expected " +
                std::to_string(kKnowledgeCacheFormatVersion));
  }
  if (file_key != key) { return fail("holds another key"); }
  if (payload_size != bytes.size() - kHeaderSize - kChecksumSize) {
    return fail("length mismatch (truncated or padded)");
  }
  const std::size_t body = bytes.size() - kChecksumSize;
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + body, sizeof checksum);
  if (checksum != fnv1a(bytes.data(), body)) { return fail("checksum mismatch"); }
  Reader r{bytes.data() + kHeaderSize, bytes.data() + body};
  ObjectKnowledge out;
  r(out);
  if (!r.ok || r.p != r.end) { return fail("payload does not match the format"); }
  return KnowledgeFileRead{std::move(out), ""};
}

KnowledgeCache::KnowledgeCache(KnowledgeCacheOptions options) : options_(std::move(options)) {}

std::string KnowledgeCache::pathFor(std::uint64_t key) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.tok", static_cast<unsigned long long>(key));
  return options_.directory + "/" + name;
}

ObjectKnowledge KnowledgeCache::getOrCompute(const twin::ObjectSpec& object, const GripperGeometry& gripper,
                                             const GraspOptions& grasps, const StablePlacementOptions& placements,
                                             CacheOutcome* outcome) const {
  KnowledgeParams params;
  params.gripper = gripper;
  params.grasps = grasps;
  params.placements = placements;
  return getOrCompute(object, params, outcome);
}

ObjectKnowledge KnowledgeCache::getOrCompute(const twin::ObjectSpec& object, const KnowledgeParams& params,
                                             CacheOutcome* outcome) const {
  CacheOutcome local;
  CacheOutcome& o = outcome ? *outcome : local;
  o = CacheOutcome{};
  const auto compute = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    ObjectKnowledge k = computeObjectKnowledge(object, params);
    o.compute_ms = msSince(t0);
    return k;
  };
  if (!options_.enabled || options_.directory.empty() || !object.mesh) {
    // Without a mesh computeObjectKnowledge throws the user-facing error.
    o.status = CacheStatus::disabled;
    return compute();
  }

  o.key = knowledgeKey(*object.mesh, object.com, params);
  o.path = pathFor(o.key);
  auto t0 = std::chrono::steady_clock::now();
  FileRead read = readFile(o.path, o.key);
  o.read_ms = msSince(t0);
  if (read.kind == FileRead::Kind::valid) {
    o.status = CacheStatus::hit;
    return std::move(read.knowledge);
  }
  o.status = read.kind == FileRead::Kind::absent ? CacheStatus::miss : CacheStatus::recomputed_corrupt;
  o.detail = read.why;
  ObjectKnowledge k = compute();

  t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(options_.directory, ec);
  std::string why;
  if (ec || !std::filesystem::is_directory(options_.directory)) {
    why = options_.directory + ": cannot create the cache directory" + (ec ? ": " + ec.message() : std::string());
  } else {
    why = writeAtomically(o.path, serializeKnowledge(o.key, k));
  }
  o.write_ms = msSince(t0);
  if (!why.empty()) {
    o.status = CacheStatus::write_failed;
    o.detail = o.detail.empty() ? why : o.detail + "; " + why;
  }
  return k;
}

}  // namespace tandem::planner
