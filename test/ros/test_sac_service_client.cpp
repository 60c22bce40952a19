// SacServiceClient against an in-process SacCommand service whose behaviour each test sets:
// answers, rejections, NaN, slowness, absence, death and return of the service.
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "hybrid_local_planner/ros/sac_service_client.h"

namespace hybrid_local_planner
{
namespace
{
using Clock = SacServiceClient::Clock;
const char* const kService = "/test_sac/sac_command";

/** A SacCommand service: echoes goal_x as linear velocity, answers as `behaviour` says. */
class FakeSacService
{
public:
  enum class Behaviour
  {
    kEcho,
    kReject,
    kNaN,
    kSlow,
  };

  FakeSacService()
  {
    advertise();
  }

  void advertise()
  {
    server_ = ros::NodeHandle().advertiseService(kService, &FakeSacService::handle, this);
  }

  void shutdown()
  {
    server_.shutdown();
  }

  std::atomic<Behaviour> behaviour{ Behaviour::kEcho };
  std::atomic<int> calls{ 0 };
  std::chrono::milliseconds delay{ 300 };  // of kSlow; set before switching to it

private:
  bool handle(SacCommand::Request& request, SacCommand::Response& response)
  {
    ++calls;
    response.model_id = "fake";
    response.inference_time_s = 0.001;
    switch (behaviour.load())
    {
      case Behaviour::kReject:
        response.success = false;
        response.error_message = "goal lies outside the costmap";
        return true;
      case Behaviour::kNaN:
        response.success = true;
        response.linear_velocity = std::numeric_limits<double>::quiet_NaN();
        response.angular_velocity = 0.1;
        return true;
      case Behaviour::kSlow:
        std::this_thread::sleep_for(delay);
        break;
      case Behaviour::kEcho:
        break;
    }
    response.success = true;
    response.linear_velocity = request.goal_x;
    response.angular_velocity = -request.goal_y;
    return true;
  }

  ros::ServiceServer server_;
};

SacCommand::Request requestWithGoal(double x, double y = 0.0)
{
  SacCommand::Request request;
  request.costmap_width = request.costmap_height = 2;
  request.costmap_data.assign(4, 0);
  request.costmap_resolution = 0.05;
  request.goal_x = x;
  request.goal_y = y;
  return request;
}

Clock::time_point in(double seconds)
{
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/** Submit and await with a deadline `timeout` ahead; also returns how long the await took. */
SacAnswer ask(SacServiceClient& client, const SacCommand::Request& request, double timeout, double* waited = nullptr)
{
  const Clock::time_point start = Clock::now();
  client.submitRequest(request);
  SacAnswer answer = client.awaitAnswer(in(timeout));
  if (waited)
    *waited = secondsSince(start);
  return answer;
}

/** Ask until the answer is ok (the first call connects) or the time is up. */
SacAnswer askUntilOk(SacServiceClient& client, const SacCommand::Request& request, double for_seconds)
{
  const Clock::time_point end = in(for_seconds);
  SacAnswer answer;
  while (Clock::now() < end)
  {
    answer = ask(client, request, 1.0);
    if (answer.status == SacAnswerStatus::kOk)
      return answer;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return answer;
}
}  // namespace

TEST(SacServiceClient, NoServiceIsReportedAtOnceNotAfterTheDeadline)
{
  SacServiceClient client("/test_sac/not_there", 0.2);
  double waited = 0.0;
  const SacAnswer answer = ask(client, requestWithGoal(0.3), 2.0, &waited);
  EXPECT_EQ(answer.status, SacAnswerStatus::kNoService);
  EXPECT_NE(answer.error.find("/test_sac/not_there"), std::string::npos) << answer.error;
  EXPECT_LT(waited, 1.0);
  EXPECT_FALSE(client.connected());
}

TEST(SacServiceClient, AwaitWithoutSubmitIsNotRequested)
{
  SacServiceClient client(kService);
  EXPECT_EQ(client.awaitAnswer(in(0.1)).status, SacAnswerStatus::kNotRequested);
}

TEST(SacServiceClient, AnswersRejectionsAndNonFiniteCommands)
{
  FakeSacService service;
  SacServiceClient client(kService, 0.1);
  SacAnswer answer = askUntilOk(client, requestWithGoal(0.4, 0.2), 5.0);
  ASSERT_EQ(answer.status, SacAnswerStatus::kOk) << answer.error;
  EXPECT_DOUBLE_EQ(answer.linear_velocity, 0.4);
  EXPECT_DOUBLE_EQ(answer.angular_velocity, -0.2);
  EXPECT_EQ(answer.model_id, "fake");
  EXPECT_DOUBLE_EQ(answer.inference_time_s, 0.001);
  EXPECT_GT(answer.latency_s, 0.0);
  EXPECT_TRUE(client.connected());

  service.behaviour = FakeSacService::Behaviour::kReject;
  answer = ask(client, requestWithGoal(0.4), 1.0);
  EXPECT_EQ(answer.status, SacAnswerStatus::kRejected);
  EXPECT_NE(answer.error.find("goal lies outside the costmap"), std::string::npos) << answer.error;
  EXPECT_EQ(answer.linear_velocity, 0.0);

  service.behaviour = FakeSacService::Behaviour::kNaN;
  answer = ask(client, requestWithGoal(0.4), 1.0);
  EXPECT_EQ(answer.status, SacAnswerStatus::kNonFinite);
  EXPECT_NE(answer.error.find("non-finite"), std::string::npos) << answer.error;
  EXPECT_EQ(answer.linear_velocity, 0.0);
}

TEST(SacServiceClient, ALateAnswerIsNeverHandedToALaterCycle)
{
  FakeSacService service;
  SacServiceClient client(kService, 0.1);
  ASSERT_EQ(askUntilOk(client, requestWithGoal(0.1), 5.0).status, SacAnswerStatus::kOk);

  service.behaviour = FakeSacService::Behaviour::kSlow;
  double waited = 0.0;
  SacAnswer answer = ask(client, requestWithGoal(0.5), 0.05, &waited);
  EXPECT_EQ(answer.status, SacAnswerStatus::kLate);
  EXPECT_LT(waited, 0.25) << "the await overran its 0.05 s deadline";
  EXPECT_GE(answer.latency_s, 0.05);

  // The slow call is still on the wire: the next request is not sent and says so at once.
  answer = ask(client, requestWithGoal(0.6), 0.05, &waited);
  EXPECT_EQ(answer.status, SacAnswerStatus::kBusy);
  EXPECT_NE(answer.error.find("still unanswered"), std::string::npos) << answer.error;
  EXPECT_LT(waited, 0.04);

  // Once the slow answer (0.5) has come and gone, a new request gets its own answer.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  service.behaviour = FakeSacService::Behaviour::kEcho;
  answer = ask(client, requestWithGoal(0.7), 1.0);
  ASSERT_EQ(answer.status, SacAnswerStatus::kOk) << answer.error;
  EXPECT_DOUBLE_EQ(answer.linear_velocity, 0.7);
}

TEST(SacServiceClient, AStalledCallIsAbandonedAndTheClientReconnects)
{
  FakeSacService service;
  service.delay = std::chrono::milliseconds(2500);
  SacServiceClient client(kService, 0.1, 0.3);
  ASSERT_EQ(askUntilOk(client, requestWithGoal(0.1), 5.0).status, SacAnswerStatus::kOk);

  service.behaviour = FakeSacService::Behaviour::kSlow;
  EXPECT_EQ(ask(client, requestWithGoal(0.2), 0.05).status, SacAnswerStatus::kLate);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  // On the wire for longer than 0.3 s: this request is not sent, and the stalled call is cut.
  EXPECT_EQ(ask(client, requestWithGoal(0.3), 0.05).status, SacAnswerStatus::kBusy);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const SacAnswer answer = ask(client, requestWithGoal(0.4), 0.05);
  EXPECT_NE(answer.status, SacAnswerStatus::kBusy) << "the stalled call still holds the client";
  EXPECT_FALSE(client.connected());

  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // the fake's handler ends
  service.behaviour = FakeSacService::Behaviour::kEcho;
  const SacAnswer back = askUntilOk(client, requestWithGoal(0.5), 5.0);
  ASSERT_EQ(back.status, SacAnswerStatus::kOk) << back.error;
  EXPECT_DOUBLE_EQ(back.linear_velocity, 0.5);
}

TEST(SacServiceClient, ReconnectsWhenTheServiceComesBack)
{
  FakeSacService service;
  SacServiceClient client(kService, 0.1);
  ASSERT_EQ(askUntilOk(client, requestWithGoal(0.2), 5.0).status, SacAnswerStatus::kOk);

  service.shutdown();
  // The broken connection fails once, then the missing service is reported without waiting.
  SacAnswer answer = ask(client, requestWithGoal(0.2), 1.0);
  EXPECT_TRUE(answer.status == SacAnswerStatus::kFailed || answer.status == SacAnswerStatus::kNoService)
      << toString(answer.status);
  double waited = 0.0;
  answer = ask(client, requestWithGoal(0.2), 1.0, &waited);
  EXPECT_EQ(answer.status, SacAnswerStatus::kNoService) << answer.error;
  EXPECT_LT(waited, 0.5);
  EXPECT_FALSE(client.connected());

  service.advertise();
  answer = askUntilOk(client, requestWithGoal(0.3), 5.0);
  ASSERT_EQ(answer.status, SacAnswerStatus::kOk) << answer.error;
  EXPECT_DOUBLE_EQ(answer.linear_velocity, 0.3);
  EXPECT_TRUE(client.connected());
}

TEST(SacServiceClient, StatusNamesAreThoseOfTheModeTopic)
{
  EXPECT_STREQ(toString(SacAnswerStatus::kOk), "ok");
  EXPECT_STREQ(toString(SacAnswerStatus::kNonFinite), "non_finite");
  EXPECT_STREQ(toString(SacAnswerStatus::kNoService), "no_service");
}
}  // namespace hybrid_local_planner

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sac_service_client");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
