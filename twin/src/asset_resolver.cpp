#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <tandem/twin/asset_resolver.hpp>
#include <utility>

namespace tandem::twin {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kFileScheme = "file://";
constexpr std::string_view kPackageScheme = "package://";

bool isRegularFile(const fs::path& p) {
  std::error_code ec;  // unreadable directories count as "not there"
  return fs::is_regular_file(p, ec);
}

// The file as an absolute, normalised path, so callers can compare and cache
// by path; nullopt when there is no regular file there.
std::optional<std::string> existing(const fs::path& p) {
  if (!isRegularFile(p)) return std::nullopt;
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  return (ec ? p : absolute).lexically_normal().string();
}

std::vector<std::string> splitPathList(std::string_view list) {
  std::vector<std::string> dirs;
  while (!list.empty()) {
    const auto colon = list.find(':');
    const auto item = list.substr(0, colon);
    if (!item.empty()) dirs.emplace_back(item);
    if (colon == std::string_view::npos) break;
    list.remove_prefix(colon + 1);
  }
  return dirs;
}

// The referrer's directory and each of its ancestors: a URDF inside
// assets/robots/panda/ names package://panda/meshes/x.dae, so the package
// folder is found next to (or above) the file without configuration.
std::vector<fs::path> referrerAncestors(const std::string& referrer_dir) {
  std::vector<fs::path> dirs;
  if (referrer_dir.empty()) return dirs;
  std::error_code ec;
  fs::path dir = fs::absolute(referrer_dir, ec).lexically_normal();
  if (ec) dir = fs::path(referrer_dir);
  while (true) {
    dirs.push_back(dir);
    const fs::path parent = dir.parent_path();
    if (parent.empty() || parent == dir) break;
    dir = parent;
  }
  return dirs;
}

}  // namespace

AssetResolver::AssetResolver(std::vector<std::string> search_dirs) : dirs_(std::move(search_dirs)) {}

AssetResolver AssetResolver::fromEnvironment(std::vector<std::string> cli_dirs) {
  AssetResolver resolver(std::move(cli_dirs));
  if (const char* env = std::getenv(kEnvVar)) {
    for (const auto& dir : splitPathList(env)) resolver.addSearchDir(dir);
  }
  return resolver;
}

void AssetResolver::addSearchDir(const std::string& dir) {
  if (!dir.empty()) dirs_.push_back(dir);
}

std::optional<std::string> AssetResolver::resolve(const std::string& uri, const std::string& referrer_dir) const {
  if (uri.empty()) return std::nullopt;
  std::string_view rest = uri;

  if (rest.starts_with(kPackageScheme)) {
    rest.remove_prefix(kPackageScheme.size());
    const auto slash = rest.find('/');
    if (slash == std::string_view::npos || slash == 0) return std::nullopt;
    const fs::path with_pkg(rest);                       // PKG/rest
    const fs::path without_pkg(rest.substr(slash + 1));  // rest
    // Explicit search dirs first, then the referrer and its ancestors.
    std::vector<fs::path> bases(dirs_.begin(), dirs_.end());
    for (auto& dir : referrerAncestors(referrer_dir)) bases.push_back(std::move(dir));
    for (const auto& base : bases) {
      if (auto found = existing(base / with_pkg)) return found;
      if (auto found = existing(base / without_pkg)) return found;
    }
    return std::nullopt;
  }

  if (rest.starts_with(kFileScheme)) rest.remove_prefix(kFileScheme.size());
  const fs::path path(rest);
  if (path.is_absolute()) return existing(path);
  // An empty referrer_dir means the working directory.
  if (auto found = existing(fs::path(referrer_dir) / path)) return found;
  for (const auto& dir : dirs_) {
    if (auto found = existing(fs::path(dir) / path)) return found;
  }
  return std::nullopt;
}

}  // namespace tandem::twin
