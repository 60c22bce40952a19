/**
 * @file sac_service_client.h
 * @brief Asks the SACPlanner service (srv/SacCommand.srv) for a command, with a deadline.
 *
 * One persistent service client lives on a worker thread. submit() hands the cycle's request to
 * that thread and returns at once; awaitAnswer() waits for the answer until a deadline and never
 * longer. An answer that arrives after its deadline is dropped when it comes in: it is never
 * handed to a later cycle. Only one request is on the wire at a time: while an earlier one is
 * still unanswered a new submit() is answered "busy" at once; a call still unanswered after
 * `stall_timeout` (a hung or dying service node whose socket stays open) is abandoned: it is left
 * to its worker thread, which ends when the call returns, and a fresh worker with a new connection
 * serves the next requests. When the service is missing or
 * its connection broke, the worker looks it up again at most every `reconnect_period` seconds
 * and reconnects when it is back; until then requests are answered "no_service" at once.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_SAC_SERVICE_CLIENT_H
#define HYBRID_LOCAL_PLANNER_ROS_SAC_SERVICE_CLIENT_H

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>


#include <hybrid_local_planner/SacCommand.h>
#include <ros/ros.h>

#include "hybrid_local_planner/hybrid/sac_command.h"

namespace hybrid_local_planner
{
/** @brief How a SAC request ended. */
enum class SacAnswerStatus
{
  kOk,            ///< the policy's command, finite
  kLate,          ///< no answer by the deadline
  kFailed,        ///< the call failed (connection lost, service died mid-call)
  kRejected,      ///< the service answered success = false
  kNonFinite,     ///< the service answered a NaN or infinite command
  kNoService,     ///< the service is not advertised (not started, or gone)
  kBusy,          ///< the previous request is still unanswered: this one was not sent
  kNotRequested,  ///< nothing was submitted this cycle
};

/** @brief Lower-case name of a status as published on ~mode ("ok", "late", ...). */
const char* toString(SacAnswerStatus status);

/** @brief The outcome of one request. */
struct SacAnswer
{
  SacAnswerStatus status = SacAnswerStatus::kNotRequested;
  /** Linear and angular velocity (m/s, rad/s); valid only when status is kOk. */
  double linear_velocity = 0.0;
  double angular_velocity = 0.0;
  /** Inference time the service reported (s; 0 without an answer). */
  double inference_time_s = 0.0;
  /** From submit() to the answer, or to the deadline when late (s). */
  double latency_s = 0.0;
  /** What went wrong ("" when status is kOk). */
  std::string error;
  /** Model that answered. */
  std::string model_id;
};

/**
 * @brief Persistent, deadline-bounded client of the SacCommand service; the core's SAC source.
 *
 * As a hybrid::SacCommandSource, submit() copies the request's costmap cells into the service
 * request (the view is valid only during the call) and await() reports kBusy and kNoService as
 * the core's kLate and kUnavailable, with the detail in the message.
 */
class SacServiceClient : public hybrid::SacCommandSource
{
public:
  using Clock = hybrid::SacClock;

  /**
   * @param service_name Service to call, resolved in the node's namespace
   *        (e.g. "/sac_planner_service/sac_command").
   * @param reconnect_period Seconds between look-ups of a missing service (> 0).
   * @param stall_timeout Seconds after which an unanswered call is abandoned (> 0).
   */
  SacServiceClient(const std::string& service_name, double reconnect_period = 0.5, double stall_timeout = 1.0);
  /**
   * Stops the worker. A call still on the wire after a second (a hung service) is left to end on
   * its own: the worker then owns everything it uses.
   */
  ~SacServiceClient();

  SacServiceClient(const SacServiceClient&) = delete;
  SacServiceClient& operator=(const SacServiceClient&) = delete;

  /**
   * @brief Send a request now (from the worker). Never blocks on the network.
   * @return false when the request was not sent (the previous one is still on the wire): the
   *         next awaitAnswer() then reports kBusy at once.
   */
  bool submitRequest(const SacCommand::Request& request);

  /** @brief The answer to the last submitRequest(), waiting at most until `deadline`. Call once per submit. */
  SacAnswer awaitAnswer(Clock::time_point deadline);

  /** @brief The service request of a core request (costmap cells copied). */
  static SacCommand::Request toServiceRequest(const hybrid::SacRequest& request);

  /** @copydoc hybrid::SacCommandSource::submit */
  void submit(const hybrid::SacRequest& request) override;

  /** @copydoc hybrid::SacCommandSource::await */
  hybrid::SacReply await(hybrid::SacClock::time_point deadline) override;

  /** @brief The service name as resolved. */
  const std::string& serviceName() const
  {
    return service_name_;
  }

  /** @brief Change the service, the look-up period and the stall timeout; takes effect with the next request. */
  void setService(const std::string& service_name, double reconnect_period, double stall_timeout);

  /** @brief Whether the persistent connection is up (the last call went through). */
  bool connected() const;

private:
  struct Shared;

  std::shared_ptr<Shared> shared_;
  std::string service_name_;
  std::thread worker_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_SAC_SERVICE_CLIENT_H
