#include "targets.hpp"

#include "commands.hpp"

#include <tandem/hw/grpc_driver.hpp>
#include <tandem/hw/twin_driver.hpp>

#include <stdexcept>

namespace tandem::cli {

namespace {

constexpr const char* kExpected = "expects twin, grpc://HOST:PORT or grpcs://HOST:PORT";

}  // namespace

TargetSpec parseTarget(const std::string& value) {
  TargetSpec t;
  t.url = value;
  if (value == "twin") return t;
  if (value.rfind("grpc://", 0) != 0 && value.rfind("grpcs://", 0) != 0) {
    throw UsageError{"--target " + std::string(kExpected) + ", got '" + value + "'"};
  }
  try {
    const hw::GrpcEndpoint endpoint = hw::parseGrpcUrl(value);
    t.kind = TargetSpec::Kind::grpc;
    t.host = endpoint.host;
    t.port = endpoint.port;
  } catch (const std::invalid_argument& e) { throw UsageError{"--target: " + std::string(e.what())}; }
  return t;
}

std::unique_ptr<hw::Driver> makeTarget(const TargetSpec& target, const twin::Scene& scene,
                                       const TargetOptions& options) {
  switch (target.kind) {
    case TargetSpec::Kind::twin: return std::make_unique<hw::TwinDriver>(scene);
    case TargetSpec::Kind::grpc: {
      hw::GrpcDriverOptions grpc;
      grpc.token = options.token;
      grpc.root_cert_file = options.root_cert_file;
      try {
        return hw::connectGrpcDriver(target.url, grpc);
      } catch (const std::invalid_argument& e) { throw UsageError{"--target: " + std::string(e.what())}; }
    }
  }
  throw UsageError{"--target " + std::string(kExpected)};
}

}  // namespace tandem::cli
