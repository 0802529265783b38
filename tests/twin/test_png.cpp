// PNG writing and reading: exact round trips, atomic replacement, and errors
// that name the path instead of crashing or leaving partial files.
#include <tandem/twin/renderer.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace tandem::twin {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("tandem_png_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t filesInDir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}));
  }
  void writeBytes(const std::string& p, const std::vector<unsigned char>& bytes) const {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }

  fs::path dir_;
};

// Every byte value appears; odd width so rows are not 4-byte aligned.
ColorImage pattern(int width, int height) {
  ColorImage img;
  img.width = width;
  img.height = height;
  img.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) {
    img.rgb[i] = static_cast<std::uint8_t>((i * 7919u + i / 3) & 0xFF);
  }
  return img;
}

// A 2x2 RGBA PNG: (255,0,0,a=0) (0,255,0,128) / (0,0,255,255) (10,20,30,40).
const std::vector<unsigned char> kRgbaPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d,
    0x24, 0x00, 0x00, 0x00, 0x16, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0x00, 0x04,
    0xff, 0x19, 0x1a, 0x40, 0xe4, 0x7f, 0x2e, 0x11, 0x39, 0x0d, 0x00, 0x2d, 0xb2, 0x04, 0xe1, 0xdd,
    0x4b, 0x58, 0x8e, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

TEST_F(PngTest, RoundTripIsExact) {
  const ColorImage img = pattern(37, 23);
  const std::string p = path("round.png");
  writePng(p, img);
  const ColorImage back = readPng(p);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_EQ(filesInDir(), 1u);  // no temporary file left behind
}

TEST_F(PngTest, OverwriteReplacesTheWholeFile) {
  const std::string p = path("img.png");
  writePng(p, pattern(64, 64));
  const ColorImage small = pattern(3, 2);
  writePng(p, small);
  const ColorImage back = readPng(p);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, small.rgb);
  EXPECT_EQ(filesInDir(), 1u);
}

TEST_F(PngTest, WritingIntoMissingDirectoryThrowsNamingPathAndLeavesNoFile) {
  const std::string p = path("no/such/dir/out.png");
  try {
    writePng(p, pattern(4, 4));
    FAIL() << "writePng did not throw";
  } catch (const std::runtime_error& e) { EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what(); }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(PngTest, WritingMalformedImageThrows) {
  ColorImage img = pattern(4, 4);
  img.rgb.pop_back();
  EXPECT_THROW(writePng(path("bad.png"), img), std::invalid_argument);
  EXPECT_THROW(writePng(path("empty.png"), ColorImage{}), std::invalid_argument);
  EXPECT_EQ(filesInDir(), 0u);
}

TEST_F(PngTest, ReadingMissingFileThrowsNamingPath) {
  const std::string p = path("missing.png");
  try {
    (void)readPng(p);
    FAIL() << "readPng did not throw";
  } catch (const std::runtime_error& e) { EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what(); }
}

TEST_F(PngTest, ReadingGarbageThrowsNamingPath) {
  const std::string p = path("garbage.png");
  std::vector<unsigned char> bytes(4096);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 131 + 7);
  writeBytes(p, bytes);
  try {
    (void)readPng(p);
    FAIL() << "readPng did not throw";
  } catch (const std::runtime_error& e) { EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what(); }
  writeBytes(p, {});
  EXPECT_THROW((void)readPng(p), std::runtime_error);
}

TEST_F(PngTest, ReadingTruncatedOrCorruptedPngThrows) {
  const std::string good = path("good.png");
  writePng(good, pattern(50, 40));
  std::ifstream in(good, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 100u);

  const std::string truncated = path("truncated.png");
  writeBytes(truncated, std::vector<unsigned char>(bytes.begin(), bytes.begin() + bytes.size() / 2));
  EXPECT_THROW((void)readPng(truncated), std::runtime_error);

  // Valid signature and header, scrambled image data (breaks the CRCs).
  std::vector<unsigned char> scrambled = bytes;
  for (std::size_t i = 40; i + 12 < scrambled.size(); ++i) scrambled[i] ^= 0x5A;
  const std::string corrupt = path("corrupt.png");
  writeBytes(corrupt, scrambled);
  EXPECT_THROW((void)readPng(corrupt), std::runtime_error);
}

TEST_F(PngTest, RgbaIsReadAsRgbWithAlphaDropped) {
  const std::string p = path("rgba.png");
  writeBytes(p, kRgbaPng);
  const ColorImage img = readPng(p);
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 2);
  const std::vector<std::uint8_t> expected = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
  EXPECT_EQ(img.rgb, expected);
}

}  // namespace
}  // namespace tandem::twin
