// grpc.health.v1 over a real loopback server: SERVING while up, NOT_SERVING
// as soon as shutdown begins.
#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

constexpr int kServing = 1;
constexpr int kNotServing = 2;

TEST(HealthServiceTest, OverallAndPlanningServiceAreServing) {
  TestServer server;
  EXPECT_EQ(CheckHealth(server.channel(), ""), kServing);
  EXPECT_EQ(CheckHealth(server.channel(), "graspd.v1.GraspPlanningService"), kServing);
}

TEST(HealthServiceTest, NotServingOnceShutdownBegins) {
  TestServer server;
  ASSERT_EQ(CheckHealth(server.channel(), ""), kServing);
  server.server().BeginShutdown();
  EXPECT_EQ(CheckHealth(server.channel(), ""), kNotServing);
  EXPECT_EQ(CheckHealth(server.channel(), "graspd.v1.GraspPlanningService"), kNotServing);
  server.server().Shutdown();
  // After shutdown the server no longer answers at all.
  EXPECT_EQ(CheckHealth(server.channel(), ""), -1);
}

TEST(HealthServiceTest, ShutdownIsIdempotentAndJoinsWorkers) {
  TestServer server;
  server.server().Shutdown();
  server.server().Shutdown();
  EXPECT_EQ(server.server().pool().running(), 0u);
}

TEST(HealthServiceTest, UnbindableAddressIsAnErrorNotACrash) {
  ServerConfig config = TestConfig();
  config.listen_address = "192.0.2.1:0";  // TEST-NET-1: no local interface has it
  GraspdServer server(config, std::make_shared<StructuredLogger>(LogFormat::kText, "off"));
  Result<int> port = server.Start();
  ASSERT_FALSE(port.ok());
  EXPECT_EQ(port.error().field, "listen_address");
  server.Shutdown();
}

}  // namespace
}  // namespace graspd::server::testing
