// AssetResolver: absolute, file://, package:// and relative URIs, the search
// order, and TANDEM_ASSET_PATH.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <tandem/twin/asset_resolver.hpp>

namespace tandem::twin {
namespace {

namespace fs = std::filesystem;

// A fresh directory tree per test, removed afterwards:
//   root/ref/robot/model.urdf's directory is root/ref/robot
//   root/search/...            a search directory
class AssetResolverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / ("tandem_asset_resolver_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "ref" / "robot");
    fs::create_directories(root_ / "search");
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string touch(const fs::path& relative) const {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
    return p.lexically_normal().string();
  }
  std::string dir(const fs::path& relative) const { return (root_ / relative).string(); }

  fs::path root_;
};

TEST_F(AssetResolverTest, AbsolutePathAsIs) {
  const std::string file = touch("search/a.stl");
  EXPECT_EQ(AssetResolver{}.resolve(file, dir("ref")), file);
  EXPECT_FALSE(AssetResolver{}.resolve(dir("search/missing.stl"), dir("ref")).has_value());
}

TEST_F(AssetResolverTest, FileSchemeIsStripped) {
  const std::string file = touch("search/a.stl");
  EXPECT_EQ(AssetResolver{}.resolve("file://" + file, ""), file);
  EXPECT_EQ(AssetResolver{}.resolve("file://a.stl", dir("search")), file);
}

TEST_F(AssetResolverTest, RelativeToReferrerBeforeSearchDirs) {
  const std::string near = touch("ref/robot/meshes/a.stl");
  const std::string far = touch("search/meshes/a.stl");
  const AssetResolver resolver({dir("search")});
  EXPECT_EQ(resolver.resolve("meshes/a.stl", dir("ref/robot")), near);
  fs::remove(near);
  EXPECT_EQ(resolver.resolve("meshes/a.stl", dir("ref/robot")), far);
}

TEST_F(AssetResolverTest, RelativePathWithDotDot) {
  const std::string file = touch("ref/meshes/a.stl");
  EXPECT_EQ(AssetResolver{}.resolve("../meshes/a.stl", dir("ref/robot")), file);
}

TEST_F(AssetResolverTest, SearchDirsInOrder) {
  fs::create_directories(root_ / "first");
  const std::string second = touch("second/a.stl");
  const AssetResolver resolver({dir("first"), dir("second")});
  EXPECT_EQ(resolver.resolve("a.stl", ""), second);
  const std::string first = touch("first/a.stl");
  EXPECT_EQ(resolver.resolve("a.stl", ""), first);
}

TEST_F(AssetResolverTest, PackageUnderSearchDirWithPackageFolder) {
  const std::string file = touch("search/panda/meshes/link0.dae");
  const AssetResolver resolver({dir("search")});
  EXPECT_EQ(resolver.resolve("package://panda/meshes/link0.dae", ""), file);
}

TEST_F(AssetResolverTest, PackageUnderSearchDirWithoutPackageFolder) {
  // The search dir is the package itself: DIR/rest.
  const std::string file = touch("search/meshes/link0.dae");
  const AssetResolver resolver({dir("search")});
  EXPECT_EQ(resolver.resolve("package://panda/meshes/link0.dae", ""), file);
}

TEST_F(AssetResolverTest, PackageFoundFromReferrerAncestors) {
  // A URDF in root/ref/robot names package://pkg/meshes/a.stl; the package
  // sits next to the referrer's parent.
  const std::string file = touch("ref/pkg/meshes/a.stl");
  EXPECT_EQ(AssetResolver{}.resolve("package://pkg/meshes/a.stl", dir("ref/robot")), file);
  // And DIR/rest on an ancestor: the referrer's own folder is the package.
  const std::string own = touch("ref/robot/meshes/b.stl");
  EXPECT_EQ(AssetResolver{}.resolve("package://robot_description/meshes/b.stl", dir("ref/robot")), own);
}

TEST_F(AssetResolverTest, UnresolvableGivesNullopt) {
  const AssetResolver resolver({dir("search")});
  EXPECT_FALSE(resolver.resolve("nothing.stl", dir("ref")).has_value());
  EXPECT_FALSE(resolver.resolve("package://pkg/nothing.stl", dir("ref")).has_value());
  EXPECT_FALSE(resolver.resolve("package://no_slash", dir("ref")).has_value());
  EXPECT_FALSE(resolver.resolve("", dir("ref")).has_value());
}

TEST_F(AssetResolverTest, DirectoryIsNotAnAsset) {
  EXPECT_FALSE(AssetResolver{}.resolve("robot", dir("ref")).has_value());
}

TEST_F(AssetResolverTest, AddSearchDirAppends) {
  AssetResolver resolver({dir("a")});
  resolver.addSearchDir(dir("b"));
  resolver.addSearchDir("");  // ignored
  EXPECT_EQ(resolver.searchDirs(), (std::vector<std::string>{dir("a"), dir("b")}));
}

TEST_F(AssetResolverTest, FromEnvironmentPutsCliDirsFirst) {
  const char* old = std::getenv(AssetResolver::kEnvVar);
  const std::string saved = old ? old : "";
  ::setenv(AssetResolver::kEnvVar, (dir("e1") + "::" + dir("e2")).c_str(), 1);
  const AssetResolver resolver = AssetResolver::fromEnvironment({dir("cli")});
  if (old)
    ::setenv(AssetResolver::kEnvVar, saved.c_str(), 1);
  else
    ::unsetenv(AssetResolver::kEnvVar);
  EXPECT_EQ(resolver.searchDirs(), (std::vector<std::string>{dir("cli"), dir("e1"), dir("e2")}));
}

TEST_F(AssetResolverTest, FromEnvironmentWithoutVariable) {
  const char* old = std::getenv(AssetResolver::kEnvVar);
  const std::string saved = old ? old : "";
  ::unsetenv(AssetResolver::kEnvVar);
  const AssetResolver resolver = AssetResolver::fromEnvironment({dir("cli")});
  if (old) ::setenv(AssetResolver::kEnvVar, saved.c_str(), 1);
  EXPECT_EQ(resolver.searchDirs(), (std::vector<std::string>{dir("cli")}));
}

}  // namespace
}  // namespace tandem::twin
