#include <tandem/hw/grpc_driver.hpp>

#include "grpc_errors.hpp"
#include "proto_convert.hpp"
#include "tandem/hw/v1/robot.grpc.pb.h"

#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace tandem::hw {

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::chrono::system_clock::time_point toSystem(Clock::time_point t) {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(t - Clock::now());
}

int milliseconds(double s) { return std::max(1, static_cast<int>(std::lround(s * 1000.0))); }

std::string readPem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("root certificate file '" + path + "' cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string formatSeconds(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

}  // namespace

struct GrpcDriver::Impl {
  std::string url;
  GrpcEndpoint endpoint;
  GrpcDriverOptions options;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::Robot::Stub> stub;

  mutable std::mutex info_mutex;
  mutable std::optional<DriverInfo> info;
  mutable Status info_status{Status::failure(ErrorCode::disconnected, "not connected yet")};

  void prepare(grpc::ClientContext& context, Clock::time_point deadline) const {
    context.set_deadline(toSystem(deadline));
    if (!options.token.empty()) context.AddMetadata("authorization", "Bearer " + options.token);
  }

  /// Connects (or reconnects) before `deadline`, backing off exponentially
  /// between attempts; false if the robot could not be reached.
  bool waitConnected(Clock::time_point deadline) const {
    double backoff = options.initial_backoff;
    while (true) {
      const grpc_connectivity_state state = channel->GetState(/*try_to_connect=*/true);
      if (state == GRPC_CHANNEL_READY) return true;
      const Clock::time_point now = Clock::now();
      if (now >= deadline) return false;
      channel->WaitForStateChange(state, toSystem(std::min(deadline, now + seconds(backoff))));
      backoff = std::min(2.0 * backoff, options.max_backoff);
    }
  }

  Status unreachable() const {
    return Status::failure(ErrorCode::disconnected,
                           "cannot reach the robot at " + url + " within " + formatSeconds(options.call_deadline));
  }

  /// A unary call with call_deadline. Reads (`idempotent`) are retried after
  /// a lost connection, with backoff, while the deadline allows.
  Status unary(const std::string& name, bool idempotent,
               const std::function<grpc::Status(grpc::ClientContext&)>& call) const {
    const Clock::time_point deadline = Clock::now() + seconds(options.call_deadline);
    double backoff = options.initial_backoff;
    for (int attempt = 1;; ++attempt) {
      if (!waitConnected(deadline)) return unreachable();
      grpc::ClientContext context;
      prepare(context, deadline);
      const grpc::Status s = call(context);
      if (s.error_code() != grpc::StatusCode::UNAVAILABLE || !idempotent ||
          Clock::now() + seconds(backoff) >= deadline) {
        Status r = fromGrpc(s, name);
        if (attempt > 1 && !r.ok()) r.message += " (after " + std::to_string(attempt) + " attempts)";
        return r;
      }
      std::this_thread::sleep_for(seconds(backoff));
      backoff = std::min(2.0 * backoff, options.max_backoff);
    }
  }

  Status fetchInfo() const {
    v1::RobotInfo reply;
    const Status s =
        unary("GetInfo", true, [&](grpc::ClientContext& c) { return stub->GetInfo(&c, v1::GetInfoRequest{}, &reply); });
    const std::lock_guard lock(info_mutex);
    info_status = s;
    if (s.ok()) info = proto::fromProto(reply);
    return s;
  }
};

GrpcDriver::GrpcDriver(const std::string& url, GrpcDriverOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->url = url;
  impl_->endpoint = parseGrpcUrl(url);
  impl_->options = std::move(options);
  const GrpcDriverOptions& o = impl_->options;
  for (const double s : {o.call_deadline, o.execute_margin, o.feedback_timeout, o.initial_backoff, o.max_backoff,
                         o.keepalive_interval, o.keepalive_timeout}) {
    if (!std::isfinite(s) || s <= 0.0) throw std::invalid_argument("GrpcDriverOptions: every time must be > 0 s");
  }
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  grpc::ChannelArguments args;
  if (impl_->endpoint.tls) {
    grpc::SslCredentialsOptions ssl;
    if (!o.root_cert_file.empty()) ssl.pem_root_certs = readPem(o.root_cert_file);
    credentials = grpc::SslCredentials(ssl);
    if (!o.tls_server_name.empty()) args.SetSslTargetNameOverride(o.tls_server_name);
  } else {
    if (!o.root_cert_file.empty()) {
      throw std::invalid_argument("driver URL '" + url + "': a root certificate needs grpcs://, not grpc://");
    }
    credentials = grpc::InsecureChannelCredentials();
  }
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, milliseconds(o.keepalive_interval));
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, milliseconds(o.keepalive_timeout));
  // Ping only while a call is open: a bridge with gRPC's default server policy
  // would answer idle pings every second with GOAWAY (too_many_pings).
  args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 0);
  args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, milliseconds(o.initial_backoff));
  args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, milliseconds(o.initial_backoff));
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, milliseconds(o.max_backoff));
  impl_->channel = grpc::CreateCustomChannel(impl_->endpoint.target(), credentials, args);
  impl_->stub = v1::Robot::NewStub(impl_->channel);
}

GrpcDriver::~GrpcDriver() = default;

DriverInfo GrpcDriver::info() const {
  {
    const std::lock_guard lock(impl_->info_mutex);
    if (impl_->info) return *impl_->info;
  }
  (void)impl_->fetchInfo();
  const std::lock_guard lock(impl_->info_mutex);
  return impl_->info.value_or(DriverInfo{});
}

Status GrpcDriver::connect() { return impl_->fetchInfo(); }

Status GrpcDriver::infoStatus() const {
  const std::lock_guard lock(impl_->info_mutex);
  return impl_->info_status;
}

ObserveResult GrpcDriver::observe() {
  v1::Observation reply;
  ObserveResult r;
  r.status = impl_->unary(
      "Observe", true, [&](grpc::ClientContext& c) { return impl_->stub->Observe(&c, v1::ObserveRequest{}, &reply); });
  if (r.status.ok()) r.observation = proto::fromProto(reply);
  return r;
}

Status GrpcDriver::gripper(const twin::GripperCommand& command) {
  v1::GripperRequest request;
  request.set_kind(command.kind == twin::GripperCommand::Kind::close ? v1::GripperRequest::CLOSE
                                                                     : v1::GripperRequest::OPEN);
  request.set_width(command.width);
  request.set_object(command.object);
  v1::GripperResult reply;
  return impl_->unary("Gripper", false,
                      [&](grpc::ClientContext& c) { return impl_->stub->Gripper(&c, request, &reply); });
}

Status GrpcDriver::streamState(double rate_hz, unsigned count,
                               const std::function<void(const JointStateSample&)>& on_sample) {
  if (count == 0) return Status::failure(ErrorCode::rejected, "StreamState: count must be > 0");
  const double span = std::isfinite(rate_hz) && rate_hz > 0.0 ? count / rate_hz : 0.0;
  const Clock::time_point deadline = Clock::now() + seconds(impl_->options.call_deadline + span);
  if (!impl_->waitConnected(deadline)) return impl_->unreachable();
  grpc::ClientContext context;
  impl_->prepare(context, deadline);
  v1::StreamStateRequest request;
  request.set_rate_hz(rate_hz);
  request.set_max_messages(count);
  auto reader = impl_->stub->StreamState(&context, request);
  v1::JointState state;
  while (reader->Read(&state)) {
    if (on_sample) on_sample({state.stamp(), proto::positionsFromProto(state), proto::velocitiesFromProto(state)});
  }
  return fromGrpc(reader->Finish(), "StreamState");
}

Status GrpcDriver::execute(const twin::JointTrajectory& t, const FeedbackFn& feedback, const CancelToken* cancel) {
  if (cancel && cancel->cancelled()) return Status::failure(ErrorCode::aborted, "cancelled by the client before start");
  if (t.positions.size() != t.time_from_start.size()) {
    return Status::failure(ErrorCode::rejected, "the trajectory has " + std::to_string(t.positions.size()) +
                                                    " points but " + std::to_string(t.time_from_start.size()) +
                                                    " times");
  }
  const GrpcDriverOptions& o = impl_->options;
  v1::ExecuteTrajectoryRequest request;
  proto::toProto(t, &request);
  for (const auto& name : t.joint_names) {
    if (o.path_tolerance != 0.0) {  // a negative or NaN one is sent, for the robot to reject
      auto* tol = request.add_path_tolerance();
      tol->set_name(name);
      tol->set_position(o.path_tolerance);
    }
    if (o.goal_tolerance != 0.0) {
      auto* tol = request.add_goal_tolerance();
      tol->set_name(name);
      tol->set_position(o.goal_tolerance);
    }
  }
  const double duration = std::isfinite(t.duration()) ? std::clamp(t.duration(), 0.0, 1e6) : 0.0;
  if (!impl_->waitConnected(Clock::now() + seconds(o.call_deadline))) return impl_->unreachable();

  grpc::ClientContext context;
  impl_->prepare(context, Clock::now() + seconds(duration + o.execute_margin));
  auto reader = impl_->stub->ExecuteTrajectory(&context, request);

  // A watchdog cancels the call when the caller cancels or the feedback stops.
  std::atomic<Clock::rep> last_event{Clock::now().time_since_epoch().count()};
  std::atomic<bool> cancelled_by_us{false}, stalled{false};
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread watchdog([&] {
    std::unique_lock lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(1), [&] { return done; })) {
      if (cancel && cancel->cancelled()) {
        cancelled_by_us = true;
        context.TryCancel();
        return;
      }
      const Clock::time_point last{Clock::duration(last_event.load())};
      if (Clock::now() - last > seconds(o.feedback_timeout)) {
        stalled = true;
        context.TryCancel();
        return;
      }
    }
  });

  std::optional<v1::ExecuteResult> result;
  v1::ExecuteTrajectoryEvent event;
  while (reader->Read(&event)) {
    last_event = Clock::now().time_since_epoch().count();
    if (event.has_result()) {
      result = event.result();
    } else if (event.has_feedback() && feedback && !(cancel && cancel->cancelled())) {
      feedback({event.feedback().time_from_start(), proto::positionsFromProto(event.feedback().actual())});
    }
  }
  {
    const std::lock_guard lock(m);
    done = true;
  }
  cv.notify_all();
  watchdog.join();
  const grpc::Status status = reader->Finish();

  if (cancelled_by_us)
    return Status::failure(ErrorCode::aborted, "cancelled by the client; the robot was told to stop");
  if (stalled) {
    return Status::failure(ErrorCode::timeout, "no feedback from the robot for " + formatSeconds(o.feedback_timeout) +
                                                   "; the call was cancelled so that it stops");
  }
  if (!status.ok()) return fromGrpc(status, "ExecuteTrajectory");
  if (!result) return Status::failure(ErrorCode::disconnected, "ExecuteTrajectory: the stream ended without a result");
  switch (result->code()) {
    case v1::RESULT_SUCCESSFUL: return Status::success();
    case v1::RESULT_INVALID_GOAL:
    case v1::RESULT_INVALID_JOINTS: return Status::failure(ErrorCode::rejected, result->message());
    default: return Status::failure(ErrorCode::aborted, result->message());
  }
}

std::unique_ptr<Driver> connectGrpcDriver(const std::string& url, GrpcDriverOptions options) {
  return std::make_unique<GrpcDriver>(url, std::move(options));
}

}  // namespace tandem::hw
