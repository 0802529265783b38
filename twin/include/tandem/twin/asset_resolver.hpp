#pragma once
// Resolves the asset URIs that scenarios and URDFs name to files on disk.
#include <optional>
#include <string>
#include <vector>

namespace tandem::twin {

/// Search order: an absolute path as is; `package://PKG/rest` as DIR/PKG/rest
/// or DIR/rest for each search directory; `file://` stripped; a relative path
/// against the referring file's directory, then each search directory.
class AssetResolver {
 public:
  /// Name of the environment variable holding extra search directories,
  /// separated by ':'.
  static constexpr const char* kEnvVar = "TANDEM_ASSET_PATH";

  AssetResolver() = default;
  explicit AssetResolver(std::vector<std::string> search_dirs);
  /// Search dirs from `cli_dirs` first, then from $TANDEM_ASSET_PATH.
  static AssetResolver fromEnvironment(std::vector<std::string> cli_dirs = {});

  void addSearchDir(const std::string& dir);
  [[nodiscard]] const std::vector<std::string>& searchDirs() const { return dirs_; }

  /// The existing file `uri` refers to, or nullopt. `referrer_dir` is the
  /// directory of the file that names the URI (may be empty).
  [[nodiscard]] std::optional<std::string> resolve(const std::string& uri, const std::string& referrer_dir) const;

 private:
  std::vector<std::string> dirs_;
};

}  // namespace tandem::twin
