#include <tandem/twin/input_error.hpp>
#include <utility>

namespace tandem::twin {
namespace {

// "FILE:LINE: KEY: MESSAGE"; ":LINE" is left out when the line is unknown (0)
// and "KEY: " when the error is not about one key (a whole file, say).
std::string formatMessage(const std::string& file, int line, const std::string& key, const std::string& message) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!key.empty()) text += key + ": ";
  text += message;
  return text;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& message)
    : std::runtime_error(formatMessage(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace tandem::twin
