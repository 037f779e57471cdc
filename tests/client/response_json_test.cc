#include "client/graspctl/response_json.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/client/plan_fixture.h"

namespace graspd::graspctl {
namespace {

TEST(ResponseJsonTest, UsesTheProtoFieldNames) {
  const nlohmann::json j = nlohmann::json::parse(ResponseToJson(testing::TinyResponse()));
  for (const char* key : {"objects", "grasps", "support_plane", "stage_timings", "total_ms",
                          "frame_id", "input_points", "request_id", "reason"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("supportPlane"));
  EXPECT_FALSE(j.contains("totalMs"));
  const auto& object = j["objects"][0];
  EXPECT_EQ(object["id"], 1);
  EXPECT_DOUBLE_EQ(object["collision_box"]["size_m"]["x"].get<double>(), 0.2);
  EXPECT_TRUE(object.contains("point_count"));
  EXPECT_TRUE(object.contains("no_grasp_reason"));
  const auto& grasp = j["grasps"][0];
  EXPECT_DOUBLE_EQ(grasp["opening_m"].get<double>(), 0.22);
  EXPECT_EQ(grasp["approach"], "APPROACH_KIND_TOP");
  EXPECT_EQ(grasp["object_id"], 1);
  EXPECT_DOUBLE_EQ(j["support_plane"]["d_m"].get<double>(), 1.0);
  EXPECT_EQ(j["stage_timings"][0]["stage"], "plane");
  EXPECT_DOUBLE_EQ(j["total_ms"].get<double>(), 1.5);
}

TEST(ResponseJsonTest, EmptyAnswerStillListsTheFields) {
  graspd::v1::PlanGraspsResponse empty;
  empty.set_reason("no objects");
  const nlohmann::json j = nlohmann::json::parse(ResponseToJson(empty));
  EXPECT_TRUE(j["objects"].is_array());
  EXPECT_TRUE(j["grasps"].is_array());
  EXPECT_TRUE(j["stage_timings"].is_array());
  EXPECT_DOUBLE_EQ(j["total_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["reason"], "no objects");
}

TEST(ResponseJsonTest, SummaryMentionsObjectsAndGrasps) {
  const std::string s = ResponseSummary(testing::TinyResponse());
  EXPECT_NE(s.find("1 object(s), 1 grasp(s)"), std::string::npos) << s;
  EXPECT_NE(s.find("APPROACH_KIND_TOP"), std::string::npos) << s;
  EXPECT_NE(s.find("plane"), std::string::npos) << s;
}

}  // namespace
}  // namespace graspd::graspctl
