// PNG files through libpng's simplified API (png_image_*), which reports
// errors as return values instead of longjmp, so garbage input cannot unwind
// through C++ frames.
#include <tandem/twin/renderer.hpp>

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace tandem::twin {

namespace {

// Larger images are refused before decoding: a corrupt or hostile header must
// not make us allocate gigabytes.
constexpr png_uint_32 kMaxSide = 1u << 15;                // px
constexpr std::size_t kMaxPixels = std::size_t{1} << 27;  // 128 Mpx

std::string systemError() { return std::strerror(errno); }

}  // namespace

void writePng(const std::string& path, const ColorImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("writePng " + path + ": image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " px with " + std::to_string(image.rgb.size()) +
                                " bytes; expected w*h*3 > 0");
  }
  // Write a sibling temporary file, then rename it over `path`: rename is
  // atomic within a directory, so readers never see a half-written PNG.
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) { throw std::runtime_error("writePng: cannot create " + path + ": " + systemError()); }
  fchmod(fd, 0644);  // mkstemp makes 0600; an image is for others to read
  std::FILE* file = fdopen(fd, "wb");
  if (file == nullptr) {
    const std::string why = systemError();
    close(fd);
    unlink(tmp.c_str());
    throw std::runtime_error("writePng: cannot open " + path + ": " + why);
  }

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_stdio(&png, file, 0, image.rgb.data(), image.width * 3, nullptr);
  std::string why = ok ? std::string() : std::string(png.message);
  png_image_free(&png);
  if (std::fflush(file) != 0 && why.empty()) why = systemError();
  if (std::fclose(file) != 0 && why.empty()) why = systemError();  // e.g. disk full
  if (!why.empty()) {
    unlink(tmp.c_str());
    throw std::runtime_error("writePng: writing " + path + " failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    why = systemError();
    unlink(tmp.c_str());
    throw std::runtime_error("writePng: cannot rename the temporary file to " + path + ": " + why);
  }
}

ColorImage readPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  // libpng reports a missing file only as a bare failure; say which.
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) { throw std::runtime_error("readPng: cannot open " + path + ": " + systemError()); }
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("readPng: " + path + " is not a readable PNG: " + why);
  }
  // 16-bit files are refused: libpng would treat them as linear light and
  // gamma-encode them, so values would not round-trip. 8-bit grey and palette
  // files expand to RGB exactly and are accepted alongside RGB and RGBA.
  if ((png.format & PNG_FORMAT_FLAG_LINEAR) != 0) {
    png_image_free(&png);
    throw std::runtime_error("readPng: " + path + " has 16-bit channels; only 8-bit RGB or RGBA PNGs are supported");
  }
  if (png.width == 0 || png.height == 0 || png.width > kMaxSide || png.height > kMaxSide ||
      std::size_t{png.width} * png.height > kMaxPixels) {
    const std::string size = std::to_string(png.width) + "x" + std::to_string(png.height);
    png_image_free(&png);
    throw std::runtime_error("readPng: " + path + " has an unsupported size " + size + " px");
  }
  // Decode as RGBA and drop alpha ourselves: the simplified API would
  // composite onto a background instead, changing the colour values.
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("readPng: " + path + " is corrupt: " + why);
  }
  ColorImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  png_image_free(&png);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  image.rgb.resize(pixels * 3);
  for (std::size_t i = 0; i < pixels; ++i) {
    image.rgb[3 * i + 0] = rgba[4 * i + 0];
    image.rgb[3 * i + 1] = rgba[4 * i + 1];
    image.rgb[3 * i + 2] = rgba[4 * i + 2];
  }
  return image;
}

}  // namespace tandem::twin
