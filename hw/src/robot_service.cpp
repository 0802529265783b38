#include "robot_service.hpp"

#include "proto_convert.hpp"

#include <tandem/twin/human_body.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace tandem::hw {

namespace {

using Clock = std::chrono::steady_clock;

/// How often a stalled or streaming call looks for cancellation (s).
constexpr double kPollPeriod = 0.002;

grpc::Status invalid(const std::string& why) { return {grpc::StatusCode::INVALID_ARGUMENT, why}; }

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

/// The commanded positions at `time` (s), linear between the points.
Eigen::VectorXd desiredAt(const twin::JointTrajectory& t, double time) {
  if (t.positions.size() == 1 || time <= t.time_from_start.front()) return t.positions.front();
  if (time >= t.time_from_start.back()) return t.positions.back();
  const auto upper = std::upper_bound(t.time_from_start.begin(), t.time_from_start.end(), time);
  const std::size_t k = static_cast<std::size_t>(upper - t.time_from_start.begin());
  const double t0 = t.time_from_start[k - 1], t1 = t.time_from_start[k];
  const double a = (time - t0) / (t1 - t0);
  return (1.0 - a) * t.positions[k - 1] + a * t.positions[k];
}

/// The first joint of `tolerances` whose |actual − desired| exceeds its bound.
std::optional<std::string> violation(const std::map<std::string, double>& tolerances, const twin::JointTrajectory& t,
                                     const Eigen::VectorXd& desired, const twin::JointPositions& actual) {
  for (std::size_t j = 0; j < t.joint_names.size(); ++j) {
    const auto tol = tolerances.find(t.joint_names[j]);
    if (tol == tolerances.end() || tol->second == 0.0) continue;
    const double error = std::abs(actual.at(t.joint_names[j]) - desired[static_cast<Eigen::Index>(j)]);
    if (error > tol->second) {
      std::ostringstream msg;
      msg << t.joint_names[j] << " is " << error << " from its command, beyond the tolerance " << tol->second;
      return msg.str();
    }
  }
  return std::nullopt;
}

std::map<std::string, double> toleranceMap(const google::protobuf::RepeatedPtrField<v1::JointTolerance>& tolerances) {
  std::map<std::string, double> m;
  for (const auto& t : tolerances) m[t.name()] = t.position();
  return m;
}

}  // namespace

RobotService::RobotService(const twin::Scene& scene, const TwinServerOptions& options)
    : options_(options),
      humans_(scene.humans),
      driver_(scene,
              [&] {
                TwinDriverOptions d = options.driver;
                d.release_slip_distance = options.faults.slip_distance;
                d.release_slip_azimuth = options.faults.slip_azimuth;
                return d;
              }()),
      rng_(options.faults.noise_seed) {
  info_ = driver_.info();
  info_.name = "tandem twin server";
  const ObserveResult o = driver_.observe();
  proto::toProto(o.observation.stamp, o.observation.joints, {}, &state_);
}

grpc::Status RobotService::admit(grpc::ServerContext* context) const {
  if (!options_.token.empty()) {
    const auto& metadata = context->client_metadata();
    const auto it = metadata.find("authorization");
    if (it == metadata.end()) {
      return {grpc::StatusCode::UNAUTHENTICATED, "no 'authorization: Bearer <token>' metadata on the call"};
    }
    const std::string value(it->second.data(), it->second.size());
    if (value != "Bearer " + options_.token) return {grpc::StatusCode::UNAUTHENTICATED, "the bearer token is wrong"};
  }
  if (options_.faults.latency_ms > 0.0) std::this_thread::sleep_for(seconds(options_.faults.latency_ms * 1e-3));
  return grpc::Status::OK;
}

void RobotService::publishState(double stamp, const twin::JointPositions& q, const twin::JointPositions& v) {
  const std::lock_guard lock(state_mutex_);
  state_.Clear();
  proto::toProto(stamp, q, v, &state_);
}

grpc::Status RobotService::reportState(const twin::Observation& o) const {
  if (!options_.on_state) return grpc::Status::OK;
  try {
    options_.on_state(o);
  } catch (const std::exception& e) {
    return {grpc::StatusCode::INTERNAL, std::string("the state hook failed: ") + e.what()};
  }
  return grpc::Status::OK;
}

grpc::Status RobotService::GetInfo(grpc::ServerContext* context, const v1::GetInfoRequest*, v1::RobotInfo* response) {
  if (grpc::Status s = admit(context); !s.ok()) return s;
  proto::toProto(info_, response);
  return grpc::Status::OK;
}

grpc::Status RobotService::StreamState(grpc::ServerContext* context, const v1::StreamStateRequest* request,
                                       grpc::ServerWriter<v1::JointState>* writer) {
  if (grpc::Status s = admit(context); !s.ok()) return s;
  const double rate = request->rate_hz();
  if (!std::isfinite(rate) || rate <= 0.0 || rate > 1000.0) {
    return invalid("rate_hz must be in (0, 1000], got " + std::to_string(rate));
  }
  const Clock::duration period = seconds(1.0 / rate);
  Clock::time_point next = Clock::now();
  for (std::uint32_t sent = 0; request->max_messages() == 0 || sent < request->max_messages(); ++sent) {
    while (Clock::now() < next) {
      if (context->IsCancelled() || shutting_down_.load()) return grpc::Status::CANCELLED;
      std::this_thread::sleep_for(std::min<Clock::duration>(next - Clock::now(), seconds(kPollPeriod)));
    }
    v1::JointState state;
    {
      const std::lock_guard lock(state_mutex_);
      state = state_;
    }
    if (!writer->Write(state)) return grpc::Status::CANCELLED;
    next += period;
  }
  return grpc::Status::OK;
}

grpc::Status RobotService::checkTolerances(const google::protobuf::RepeatedPtrField<v1::JointTolerance>& tolerances,
                                           const char* which) const {
  for (const auto& t : tolerances) {
    const bool known =
        std::any_of(info_.joints.begin(), info_.joints.end(), [&](const JointInfo& j) { return j.name == t.name(); });
    if (!known) return invalid(std::string(which) + " names an unknown joint '" + t.name() + "'");
    if (!std::isfinite(t.position()) || t.position() < 0.0) {
      return invalid(std::string(which) + " of " + t.name() + " must be finite and >= 0, got " +
                     std::to_string(t.position()));
    }
  }
  return grpc::Status::OK;
}

grpc::Status RobotService::ExecuteTrajectory(grpc::ServerContext* context, const v1::ExecuteTrajectoryRequest* request,
                                             grpc::ServerWriter<v1::ExecuteTrajectoryEvent>* writer) {
  if (grpc::Status s = admit(context); !s.ok()) return s;
  // Everything is checked before anything moves.
  const twin::JointTrajectory t = proto::fromProto(*request);
  if (Status s = validateTrajectory(t, info_); !s.ok()) return invalid(s.message);
  if (grpc::Status s = checkTolerances(request->path_tolerance(), "path_tolerance"); !s.ok()) return s;
  if (grpc::Status s = checkTolerances(request->goal_tolerance(), "goal_tolerance"); !s.ok()) return s;
  const std::map<std::string, double> path_tolerance = toleranceMap(request->path_tolerance());
  const std::map<std::string, double> goal_tolerance = toleranceMap(request->goal_tolerance());

  if (executing_.exchange(true)) return {grpc::StatusCode::ABORTED, "another trajectory is executing"};
  struct Release {
    std::atomic<bool>& flag;
    ~Release() { flag.store(false); }
  } release{executing_};
  const std::lock_guard lock(driver_mutex_);

  const TwinFaults& faults = options_.faults;
  CancelToken stop;  // set to stop the robot at the next control step
  bool dropped = false, client_gone = false, stalled = false;
  std::optional<std::string> path_violation;
  double reached = t.time_from_start.front();
  twin::JointPositions previous;
  double previous_time = reached;
  const Clock::time_point start = Clock::now();

  const FeedbackFn on_step = [&](const ExecutionFeedback& f) {
    if (faults.drop_at && f.time_from_start >= *faults.drop_at) {
      dropped = true;
      stop.cancel();
      return;
    }
    if (faults.stall_at && f.time_from_start >= *faults.stall_at) {
      // Stalled: no motion, no feedback, until the client gives up.
      stalled = true;
      while (!context->IsCancelled() && !shutting_down_.load()) std::this_thread::sleep_for(seconds(kPollPeriod));
      client_gone = true;
      stop.cancel();
      return;
    }
    if (options_.time_scale > 0.0) {
      std::this_thread::sleep_until(start +
                                    seconds((f.time_from_start - t.time_from_start.front()) / options_.time_scale));
    }
    if (context->IsCancelled() || shutting_down_.load()) {
      client_gone = true;
      stop.cancel();
      return;
    }
    reached = f.time_from_start;
    const Eigen::VectorXd desired = desiredAt(t, f.time_from_start);
    if (auto why = violation(path_tolerance, t, desired, f.positions)) {
      path_violation = "at t = " + std::to_string(f.time_from_start) + " s: " + *why;
      stop.cancel();
      return;
    }
    twin::JointPositions velocity;
    const double dt = f.time_from_start - previous_time;
    for (const auto& [name, q] : f.positions) {
      const auto p = previous.find(name);
      velocity[name] = (p == previous.end() || dt <= 0.0) ? 0.0 : (q - p->second) / dt;
    }
    previous = f.positions;
    previous_time = f.time_from_start;
    publishState(driver_.clock(), f.positions, velocity);

    v1::ExecuteTrajectoryEvent event;
    auto* feedback = event.mutable_feedback();
    feedback->set_time_from_start(f.time_from_start);
    proto::toProto(driver_.clock(), f.positions, velocity, feedback->mutable_actual());
    for (Eigen::Index j = 0; j < desired.size(); ++j) feedback->add_desired(desired[j]);
    if (!writer->Write(event)) {
      client_gone = true;
      stop.cancel();
    }
  };
  const Status outcome = driver_.execute(t, on_step, &stop);
  const twin::Observation rest = driver_.observe().observation;
  const twin::JointPositions& at_rest = rest.joints;
  publishState(driver_.clock(), at_rest, {});
  if (grpc::Status s = reportState(rest); !s.ok()) return s;

  if (dropped) {
    return {grpc::StatusCode::UNAVAILABLE,
            "connection dropped at t = " + std::to_string(*faults.drop_at) + " s (fault injection); the robot stopped"};
  }
  if (client_gone) {
    return {grpc::StatusCode::CANCELLED, std::string(stalled ? "stalled (fault injection); " : "") +
                                             "the call ended; the robot stopped at t = " + std::to_string(reached) +
                                             " s"};
  }
  v1::ExecuteTrajectoryEvent event;
  auto* result = event.mutable_result();
  if (path_violation) {
    result->set_code(v1::RESULT_PATH_TOLERANCE_VIOLATED);
    result->set_message(*path_violation);
  } else if (outcome.code == ErrorCode::aborted) {
    result->set_code(v1::RESULT_ABORTED);
    result->set_message(outcome.message);
  } else if (!outcome.ok()) {
    return invalid(outcome.message);
  } else if (auto why = violation(goal_tolerance, t, t.positions.back(), at_rest)) {
    result->set_code(v1::RESULT_GOAL_TOLERANCE_VIOLATED);
    result->set_message("at the end: " + *why);
  } else {
    result->set_code(v1::RESULT_SUCCESSFUL);
  }
  writer->Write(event);
  return grpc::Status::OK;
}

grpc::Status RobotService::Gripper(grpc::ServerContext* context, const v1::GripperRequest* request,
                                   v1::GripperResult* response) {
  if (grpc::Status s = admit(context); !s.ok()) return s;
  if (!std::isfinite(request->width()) || request->width() < 0.0) {
    return invalid("gripper width must be a finite, non-negative number of metres, got " +
                   std::to_string(request->width()));
  }
  twin::GripperCommand command;
  command.kind = request->kind() == v1::GripperRequest::CLOSE ? twin::GripperCommand::Kind::close
                                                              : twin::GripperCommand::Kind::open;
  command.width = request->width();
  command.object = request->object();
  const std::lock_guard lock(driver_mutex_);  // after any executing trajectory
  const Status s = driver_.gripper(command);
  if (!s.ok()) {
    return {s.code == ErrorCode::rejected ? grpc::StatusCode::INVALID_ARGUMENT : grpc::StatusCode::ABORTED, s.message};
  }
  const twin::Observation o = driver_.observe().observation;
  publishState(o.stamp, o.joints, {});
  if (grpc::Status hook = reportState(o); !hook.ok()) return hook;
  response->set_width(o.gripper_width);
  response->set_held_object(o.held_object.value_or(""));
  return grpc::Status::OK;
}

grpc::Status RobotService::Observe(grpc::ServerContext* context, const v1::ObserveRequest*, v1::Observation* response) {
  if (grpc::Status s = admit(context); !s.ok()) return s;
  const std::lock_guard lock(driver_mutex_);
  twin::Observation o = driver_.observe().observation;
  if (options_.faults.noise_sigma > 0.0) {
    std::normal_distribution<double> noise(0.0, options_.faults.noise_sigma);
    for (auto& [name, X] : o.objects) X.translation() += Eigen::Vector3d(noise(rng_), noise(rng_), noise(rng_));
  }
  proto::toProto(o, response);
  for (auto& h : *response->mutable_humans()) {
    const auto spec =
        std::find_if(humans_.begin(), humans_.end(), [&](const twin::HumanSpec& s) { return s.name == h.name(); });
    if (spec == humans_.end()) continue;
    twin::HumanSpec seen = *spec;
    seen.pose = o.humans.at(h.name());
    proto::toProto(twin::humanFrames(seen).X_W_eye, h.mutable_head());
  }
  return grpc::Status::OK;
}

}  // namespace tandem::hw
