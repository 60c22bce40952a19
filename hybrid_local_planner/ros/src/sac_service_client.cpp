#include "hybrid_local_planner/ros/sac_service_client.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <ros/time.h>

namespace hybrid_local_planner
{
namespace
{
double secondsBetween(SacServiceClient::Clock::time_point from, SacServiceClient::Clock::time_point to)
{
  return std::chrono::duration<double>(to - from).count();
}

SacAnswer failure(SacAnswerStatus status, std::string error)
{
  SacAnswer answer;
  answer.status = status;
  answer.error = std::move(error);
  return answer;
}
}  // namespace

const char* toString(SacAnswerStatus status)
{
  switch (status)
  {
    case SacAnswerStatus::kOk:
      return "ok";
    case SacAnswerStatus::kLate:
      return "late";
    case SacAnswerStatus::kFailed:
      return "failed";
    case SacAnswerStatus::kRejected:
      return "rejected";
    case SacAnswerStatus::kNonFinite:
      return "non_finite";
    case SacAnswerStatus::kNoService:
      return "no_service";
    case SacAnswerStatus::kBusy:
      return "busy";
    case SacAnswerStatus::kNotRequested:
      return "not_requested";
  }
  return "unknown";
}

/** Everything the worker thread touches: it outlives the client when a call hangs. */
struct SacServiceClient::Shared
{
  std::mutex mutex;
  std::condition_variable wake_worker;
  std::condition_variable answer_ready;
  bool stopping = false;
  bool worker_done = false;
  bool in_flight = false;       // the worker holds a request
  bool has_job = false;         // a request waits for the worker
  bool skipped = false;         // the last submit() was refused as busy
  bool awaited = true;          // the last submit() has been awaited
  std::uint64_t submitted = 0;  // sequence number of the last accepted submit()
  std::uint64_t answered = 0;   // sequence number of the newest answer
  Clock::time_point submit_time;
  Clock::time_point in_flight_since;
  SacCommand::Request job;
  SacAnswer answer;
  bool connected = false;
  std::string service_name;
  double reconnect_period = 0.5;
  double stall_timeout = 1.0;
  // Keeps the node started (service look-ups need it) for as long as the worker runs.
  std::unique_ptr<ros::NodeHandle> node;

  // Worker-only.
  ros::ServiceClient client;
  bool have_client = false;
  std::string client_service;
  Clock::time_point next_lookup;

  SacAnswer call(SacCommand::Request& request, const std::string& name);
  void run();
};

SacAnswer SacServiceClient::Shared::call(SacCommand::Request& request, const std::string& name)
{
  if (have_client && client_service != name)
  {
    client.shutdown();
    have_client = false;
  }
  if (!have_client)
  {
    const Clock::time_point now = Clock::now();
    if (now < next_lookup)
      return failure(SacAnswerStatus::kNoService, "service " + name + " is not available");
    next_lookup = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(reconnect_period));
    if (!ros::service::exists(name, false))
      return failure(SacAnswerStatus::kNoService, "service " + name + " is not available");
    client = node->serviceClient<SacCommand>(name, true);
    client_service = name;
    have_client = true;
  }
  SacCommand srv;
  srv.request = std::move(request);
  if (!client.call(srv))
  {
    client.shutdown();
    have_client = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      connected = false;
    }
    return failure(SacAnswerStatus::kFailed, "call to " + name + " failed (the service went away or refused the connection)");
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    connected = true;
  }
  SacAnswer answer;
  answer.inference_time_s = std::isfinite(srv.response.inference_time_s) ? srv.response.inference_time_s : 0.0;
  answer.model_id = srv.response.model_id;
  if (!srv.response.success)
  {
    answer.status = SacAnswerStatus::kRejected;
    answer.error = "the service rejected the request: " + srv.response.error_message;
  }
  else if (!std::isfinite(srv.response.linear_velocity) || !std::isfinite(srv.response.angular_velocity))
  {
    char text[160];
    std::snprintf(text, sizeof(text), "the service answered a non-finite command (%g, %g)",
                  srv.response.linear_velocity, srv.response.angular_velocity);
    answer.status = SacAnswerStatus::kNonFinite;
    answer.error = text;
  }
  else
  {
    answer.status = SacAnswerStatus::kOk;
    answer.linear_velocity = srv.response.linear_velocity;
    answer.angular_velocity = srv.response.angular_velocity;
  }
  return answer;
}

void SacServiceClient::Shared::run()
{
  std::unique_lock<std::mutex> lock(mutex);
  while (true)
  {
    wake_worker.wait(lock, [this]() { return stopping || has_job; });
    if (stopping)
      break;
    SacCommand::Request request;
    std::swap(request, job);
    has_job = false;
    const std::uint64_t sequence = submitted;
    const Clock::time_point started = submit_time;
    const std::string name = service_name;
    lock.unlock();
    SacAnswer result = call(request, name);
    result.latency_s = secondsBetween(started, Clock::now());
    lock.lock();
    in_flight = false;
    // Kept only for the cycle that is still waiting for it: awaitAnswer() compares sequences,
    // and a newer submit() makes this one stale.
    answered = sequence;
    answer = std::move(result);
    answer_ready.notify_all();
  }
  if (have_client)
    client.shutdown();
  worker_done = true;
  answer_ready.notify_all();
}

SacServiceClient::SacServiceClient(const std::string& service_name, double reconnect_period, double stall_timeout)
  : shared_(std::make_shared<Shared>()), service_name_(ros::names::resolve(service_name))
{
  shared_->service_name = service_name_;
  shared_->node.reset(new ros::NodeHandle());
  shared_->reconnect_period = (std::isfinite(reconnect_period) && reconnect_period > 0.0) ? reconnect_period : 0.5;
  shared_->stall_timeout = (std::isfinite(stall_timeout) && stall_timeout > 0.0) ? stall_timeout : 1.0;
  std::shared_ptr<Shared> shared = shared_;
  worker_ = std::thread([shared]() { shared->run(); });
}

SacServiceClient::~SacServiceClient()
{
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->stopping = true;
  shared_->wake_worker.notify_all();
  const bool done =
      shared_->answer_ready.wait_for(lock, std::chrono::seconds(1), [this]() { return shared_->worker_done; });
  lock.unlock();
  if (done)
    worker_.join();
  else
    worker_.detach();  // the call on the wire ends when the service answers or goes away
}

void SacServiceClient::setService(const std::string& service_name, double reconnect_period, double stall_timeout)
{
  std::lock_guard<std::mutex> lock(shared_->mutex);
  const std::string resolved = ros::names::resolve(service_name);
  if (resolved != service_name_)
    shared_->connected = false;
  service_name_ = resolved;
  shared_->service_name = service_name_;
  if (std::isfinite(reconnect_period) && reconnect_period > 0.0)
    shared_->reconnect_period = reconnect_period;
  if (std::isfinite(stall_timeout) && stall_timeout > 0.0)
    shared_->stall_timeout = stall_timeout;
}

bool SacServiceClient::connected() const
{
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->connected;
}

bool SacServiceClient::submitRequest(const SacCommand::Request& request)
{
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->awaited = false;
  if (shared_->in_flight)
  {
    shared_->skipped = true;
    if (secondsBetween(shared_->in_flight_since, Clock::now()) > shared_->stall_timeout)
    {
      // The stalled call is left to its worker, which ends once the call returns; a fresh worker with
      // its own connection serves the next cycles. (Shutting the worker's client down from this
      // thread races with the call inside roscpp.)
      std::shared_ptr<Shared> fresh = std::make_shared<Shared>();
      fresh->service_name = shared_->service_name;
      fresh->reconnect_period = shared_->reconnect_period;
      fresh->stall_timeout = shared_->stall_timeout;
      fresh->node.reset(new ros::NodeHandle());
      fresh->skipped = true;  // this cycle still reports the stalled request as busy
      fresh->awaited = false;
      fresh->in_flight_since = shared_->in_flight_since;
      shared_->stopping = true;
      shared_->wake_worker.notify_all();
      lock.unlock();
      worker_.detach();
      shared_ = fresh;
      worker_ = std::thread([fresh]() { fresh->run(); });
    }
    return false;
  }
  shared_->skipped = false;
  shared_->job = request;
  shared_->has_job = true;
  shared_->in_flight = true;
  shared_->submit_time = Clock::now();
  shared_->in_flight_since = shared_->submit_time;
  ++shared_->submitted;
  shared_->wake_worker.notify_one();
  return true;
}

SacAnswer SacServiceClient::awaitAnswer(Clock::time_point deadline)
{
  std::unique_lock<std::mutex> lock(shared_->mutex);
  if (shared_->awaited)
    return failure(SacAnswerStatus::kNotRequested, "no request was submitted this cycle");
  shared_->awaited = true;
  if (shared_->skipped)
  {
    char text[160];
    std::snprintf(text, sizeof(text), "not sent: the previous request (%.3f s ago) is still unanswered",
                  secondsBetween(shared_->in_flight_since, Clock::now()));
    return failure(SacAnswerStatus::kBusy, text);
  }
  const std::uint64_t sequence = shared_->submitted;
  const bool answered =
      shared_->answer_ready.wait_until(lock, deadline, [&]() { return shared_->answered == sequence; });
  if (!answered)
  {
    const double waited = secondsBetween(shared_->submit_time, Clock::now());
    char text[160];
    std::snprintf(text, sizeof(text), "no answer within %.3f s", waited);
    SacAnswer late = failure(SacAnswerStatus::kLate, text);
    late.latency_s = waited;
    return late;
  }
  return shared_->answer;
}
SacCommand::Request SacServiceClient::toServiceRequest(const hybrid::SacRequest& request)
{
  SacCommand::Request out;
  const CostmapView& costmap = request.costmap;
  if (!costmap.empty())
    out.costmap_data.assign(costmap.data, costmap.data + costmap.cellCount());
  out.costmap_width = costmap.size_x;
  out.costmap_height = costmap.size_y;
  out.costmap_resolution = costmap.resolution;
  out.costmap_origin_x = costmap.origin_x;
  out.costmap_origin_y = costmap.origin_y;
  out.robot_x = request.pose.x;
  out.robot_y = request.pose.y;
  out.robot_yaw = request.pose.yaw;
  out.goal_x = request.goal_x;
  out.goal_y = request.goal_y;
  out.current_linear_velocity = request.velocity.vx;
  out.current_angular_velocity = request.velocity.vth;
  // The service stacks a polar-v2 model's earlier costmaps by this time; simulated time included.
  try
  {
    out.stamp = ros::Time::isValid() ? ros::Time::now().toSec() : 0.0;
  }
  catch (const ros::TimeNotInitializedException&)
  {
    out.stamp = 0.0;
  }
  return out;
}

void SacServiceClient::submit(const hybrid::SacRequest& request)
{
  submitRequest(toServiceRequest(request));
}

hybrid::SacReply SacServiceClient::await(hybrid::SacClock::time_point deadline)
{
  const SacAnswer answer = awaitAnswer(deadline);
  hybrid::SacReply reply;
  reply.linear = answer.linear_velocity;
  reply.angular = answer.angular_velocity;
  reply.inference_time_s = answer.inference_time_s;
  reply.message = answer.error;
  switch (answer.status)
  {
    case SacAnswerStatus::kOk:
      reply.status = hybrid::SacStatus::kOk;
      break;
    case SacAnswerStatus::kLate:
      reply.status = hybrid::SacStatus::kLate;
      break;
    case SacAnswerStatus::kBusy:
      reply.status = hybrid::SacStatus::kLate;
      break;
    case SacAnswerStatus::kFailed:
      reply.status = hybrid::SacStatus::kFailed;
      break;
    case SacAnswerStatus::kRejected:
      reply.status = hybrid::SacStatus::kRejected;
      break;
    case SacAnswerStatus::kNonFinite:
      reply.status = hybrid::SacStatus::kNonFinite;
      break;
    case SacAnswerStatus::kNoService:
      reply.status = hybrid::SacStatus::kUnavailable;
      break;
    case SacAnswerStatus::kNotRequested:
      reply.status = hybrid::SacStatus::kNotAsked;
      break;
  }
  return reply;
}
}  // namespace hybrid_local_planner
