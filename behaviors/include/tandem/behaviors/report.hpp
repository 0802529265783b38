#pragma once
// Writes a RunReport as DIR/report.json (format in docs/report.md) and a
// DIR/report.html page that shows each step's picture with its outcome.
#include <tandem/behaviors/run_report.hpp>

#include <string>

namespace tandem::behaviors {

/// The report as JSON text (2-space indented).
[[nodiscard]] std::string reportJson(const RunReport& report);

/// Writes `text` to `path` through a temporary file and a rename, so no
/// partial file is ever left. Throws std::runtime_error naming the path.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Writes DIR/report.json and DIR/report.html. Throws std::runtime_error
/// naming the file on failure.
void writeReport(const std::string& dir, const RunReport& report);

}  // namespace tandem::behaviors
