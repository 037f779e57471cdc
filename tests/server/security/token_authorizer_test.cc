#include "server/security/token_authorizer.h"

#include <gtest/gtest.h>

#include "server/security/method_access.h"

namespace graspd::server {
namespace {

constexpr char kPlan[] = "/graspd.v1.GraspPlanningService/PlanGrasps";
constexpr char kCapture[] = "/graspd.v1.CaptureService/ReconstructCapture";
constexpr char kDemo[] = "/graspd.v1.DemonstrationService/AnalyzeDemonstration";
constexpr char kAttach[] = "/graspd.v1.RobotService/Attach";
constexpr char kPick[] = "/graspd.v1.RobotService/Pick";
constexpr char kList[] = "/graspd.v1.RobotService/ListRobots";
constexpr char kStop[] = "/graspd.v1.RobotService/EmergencyStop";
constexpr char kHealth[] = "/grpc.health.v1.Health/Check";
constexpr char kReflection[] = "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo";

TEST(MethodAccessTest, RolesTable) {
  for (const char* m : {kPlan, kCapture, kDemo, kList}) {
    EXPECT_TRUE(RoleAllows(Role::kPlanner, m)) << m;
    EXPECT_TRUE(RoleAllows(Role::kOperator, m)) << m;
    EXPECT_FALSE(RoleAllows(Role::kBridge, m)) << m;
  }
  EXPECT_FALSE(RoleAllows(Role::kPlanner, kPick));
  EXPECT_TRUE(RoleAllows(Role::kOperator, kPick));
  EXPECT_FALSE(RoleAllows(Role::kBridge, kPick));
  EXPECT_TRUE(RoleAllows(Role::kBridge, kAttach));
  EXPECT_FALSE(RoleAllows(Role::kOperator, kAttach));
  EXPECT_FALSE(RoleAllows(Role::kPlanner, kAttach));
  EXPECT_EQ(AccessFor(kHealth), MethodAccess::kPublic);
  EXPECT_EQ(AccessFor("/grpc.health.v1.Health/Watch"), MethodAccess::kPublic);
  EXPECT_EQ(AccessFor(kReflection), MethodAccess::kAnyToken);
  EXPECT_EQ(AccessFor(kStop), MethodAccess::kAnyToken);
  EXPECT_EQ(AccessFor(kPlan), MethodAccess::kRoleChecked);
  // Deny by default: unknown services and the bare service prefix.
  EXPECT_FALSE(RoleAllows(Role::kOperator, "/other.Service/Call"));
  EXPECT_FALSE(RoleAllows(Role::kOperator, "/graspd.v1.GraspPlanningService/"));
  EXPECT_FALSE(RoleAllows(Role::kOperator, "/graspd.v1.RobotService/Unknown"));
}

class TokenAuthorizerTest : public ::testing::Test {
 protected:
  TokenAuthorizer authorizer_{
      {{"planner-1", "planner-token-0123456789", {Role::kPlanner}, std::nullopt},
       {"cell-1-bridge",
        "bridge-token-0123456789",
        {Role::kBridge},
        std::vector<std::string>{"cell-1"}}}};
};

TEST_F(TokenAuthorizerTest, AValidTokensRobotsComeWithTheDecision) {
  const AuthDecision bridge =
      authorizer_.Check("/graspd.v1.RobotService/Attach", "Bearer bridge-token-0123456789");
  EXPECT_EQ(bridge.verdict, AuthVerdict::kAllowed);
  EXPECT_EQ(bridge.robots, std::vector<std::string>{"cell-1"});
  EXPECT_EQ(authorizer_.Check(kPlan, "Bearer planner-token-0123456789").robots, std::nullopt);
}

TEST_F(TokenAuthorizerTest, Verdicts) {
  AuthDecision d = authorizer_.Check(kPlan, "Bearer planner-token-0123456789");
  EXPECT_EQ(d.verdict, AuthVerdict::kAllowed);
  EXPECT_EQ(d.client_name, "planner-1");

  d = authorizer_.Check(kPlan, std::nullopt);
  EXPECT_EQ(d.verdict, AuthVerdict::kUnauthenticated);
  EXPECT_EQ(d.message, "missing authorization: Bearer <token>");
  d = authorizer_.Check(kPlan, "planner-token-0123456789");
  EXPECT_EQ(d.verdict, AuthVerdict::kUnauthenticated);
  EXPECT_EQ(d.message, "authorization must be 'Bearer <token>'");
  d = authorizer_.Check(kPlan, "Bearer planner-token-012345678");  // a prefix
  EXPECT_EQ(d.verdict, AuthVerdict::kUnauthenticated);
  EXPECT_EQ(d.message, "unknown token");
  EXPECT_EQ(d.client_name, "");

  d = authorizer_.Check(kPlan, "Bearer bridge-token-0123456789");
  EXPECT_EQ(d.verdict, AuthVerdict::kPermissionDenied);
  EXPECT_EQ(d.message, "client 'cell-1-bridge' may not call " + std::string(kPlan));
  EXPECT_EQ(d.message.find("token-0123456789"), std::string::npos);

  EXPECT_EQ(authorizer_.Check(kAttach, "Bearer bridge-token-0123456789").verdict,
            AuthVerdict::kAllowed);
  EXPECT_EQ(authorizer_.Check(kStop, "Bearer bridge-token-0123456789").verdict,
            AuthVerdict::kAllowed);
  EXPECT_EQ(authorizer_.Check(kStop, std::nullopt).verdict, AuthVerdict::kUnauthenticated);
  EXPECT_EQ(authorizer_.Check(kReflection, "Bearer planner-token-0123456789").verdict,
            AuthVerdict::kAllowed);
  EXPECT_EQ(authorizer_.Check(kReflection, std::nullopt).verdict, AuthVerdict::kUnauthenticated);
  // Health: allowed with no token or a wrong one; a valid one still names the client.
  EXPECT_EQ(authorizer_.Check(kHealth, std::nullopt).verdict, AuthVerdict::kAllowed);
  EXPECT_EQ(authorizer_.Check(kHealth, "Bearer wrong").verdict, AuthVerdict::kAllowed);
  EXPECT_EQ(authorizer_.Check(kHealth, "Bearer bridge-token-0123456789").client_name,
            "cell-1-bridge");
}

TEST(ConstantTimeEqualsTest, ComparesWholeStrings) {
  EXPECT_TRUE(ConstantTimeEquals("abc", "abc"));
  EXPECT_TRUE(ConstantTimeEquals("", ""));
  EXPECT_FALSE(ConstantTimeEquals("abc", "abd"));
  EXPECT_FALSE(ConstantTimeEquals("abc", "abcd"));
  EXPECT_FALSE(ConstantTimeEquals("abcd", "abc"));
  EXPECT_FALSE(ConstantTimeEquals("", "a"));
  EXPECT_FALSE(ConstantTimeEquals(std::string_view("a\0b", 3), std::string_view("a\0c", 3)));
}

}  // namespace
}  // namespace graspd::server
