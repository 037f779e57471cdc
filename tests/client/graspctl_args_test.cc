#include "client/graspctl/args.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace graspd::graspctl {
namespace {

ParseOutcome Parse(const std::vector<std::string>& words) {
  std::vector<const char*> argv = {"graspctl"};
  for (const auto& w : words) argv.push_back(w.c_str());
  return ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
}

TEST(GraspctlArgsTest, HealthWithServer) {
  ParseOutcome o = Parse({"--server", "10.0.0.1:6000", "health"});
  ASSERT_TRUE(o.args) << o.message;
  EXPECT_EQ(o.args->server, "10.0.0.1:6000");
  EXPECT_EQ(o.args->command, Command::kHealth);
}

TEST(GraspctlArgsTest, PlanWithEveryOption) {
  ParseOutcome o = Parse({"--server",      "h:1",          "plan",
                          "--cloud",       "a.pcd",        "--planner",
                          "auto",          "--roi",        "-0.5,-0.4,0.3,0.5,0.4,1.5",
                          "--gripper",     "0.1,0.05",     "--gravity",
                          "0,1,0",         "--max-grasps", "3",
                          "--deadline-ms", "800",          "--json",
                          "--png",         "o.png",        "--ply",
                          "o.ply"});
  ASSERT_TRUE(o.args) << o.message;
  const PlanArgs& p = o.args->plan;
  EXPECT_EQ(o.args->command, Command::kPlan);
  EXPECT_EQ(p.scene.cloud_path, "a.pcd");
  EXPECT_EQ(p.planner, "auto");
  ASSERT_TRUE(p.roi);
  EXPECT_DOUBLE_EQ((*p.roi)[0], -0.5);
  EXPECT_DOUBLE_EQ((*p.roi)[5], 1.5);
  EXPECT_EQ(p.gripper, (std::vector<double>{0.1, 0.05}));
  ASSERT_TRUE(p.gravity);
  EXPECT_EQ(*p.gravity, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(p.max_grasps, 3u);
  EXPECT_EQ(p.deadline_ms, 800);
  EXPECT_TRUE(p.json);
  EXPECT_EQ(p.png_path, "o.png");
  EXPECT_EQ(p.ply_path, "o.ply");
}

TEST(GraspctlArgsTest, ServerFlagMayFollowTheCommand) {
  ParseOutcome o = Parse({"plan", "--example", "--server", "h:2"});
  ASSERT_TRUE(o.args) << o.message;
  EXPECT_EQ(o.args->server, "h:2");
  EXPECT_TRUE(o.args->plan.scene.example);
}

TEST(GraspctlArgsTest, SceneSourceMustBeExactlyOne) {
  for (const auto& words :
       std::vector<std::vector<std::string>>{{"plan"},
                                             {"plan", "--example", "--cloud", "a.pcd"},
                                             {"plan", "--scene", "s", "--example"}}) {
    ParseOutcome o = Parse(words);
    EXPECT_FALSE(o.args);
    EXPECT_EQ(o.exit_code, 2);
    EXPECT_NE(o.message.find("exactly one of --cloud, --scene, --example"), std::string::npos)
        << o.message;
  }
  EXPECT_EQ(Parse({"plan", "--example", "--packed"}).exit_code, 2);
}

TEST(GraspctlArgsTest, BadListsAreUsageErrorsNamingTheFlag) {
  ParseOutcome roi = Parse({"plan", "--example", "--roi", "1,2,3"});
  EXPECT_EQ(roi.exit_code, 2);
  EXPECT_EQ(roi.message.rfind("error: INVALID_ARGUMENT: --roi:", 0), 0u) << roi.message;
  EXPECT_EQ(Parse({"plan", "--example", "--roi", "0,0,0,-1,1,1"}).exit_code, 2);  // min > max
  EXPECT_EQ(Parse({"plan", "--example", "--gripper", "abc"}).exit_code, 2);
  EXPECT_EQ(Parse({"plan", "--example", "--gripper", "-0.1"}).exit_code, 2);
  EXPECT_EQ(Parse({"plan", "--example", "--gravity", "0,0,0"}).exit_code, 2);
  EXPECT_EQ(Parse({"plan", "--example", "--gravity", "0,nan,1"}).exit_code, 2);
  EXPECT_EQ(Parse({"plan", "--example", "--planner", "magic"}).exit_code, 2);
}

TEST(GraspctlArgsTest, UnknownCommandOrFlagIsUsageError) {
  EXPECT_EQ(Parse({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(Parse({}).exit_code, 2);
  EXPECT_EQ(Parse({"health", "--nope"}).exit_code, 2);
  EXPECT_EQ(Parse({"upload"}).exit_code, 2);  // file required
}

TEST(GraspctlArgsTest, HelpIsNotAnError) {
  ParseOutcome o = Parse({"plan", "--help"});
  EXPECT_FALSE(o.args);
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.message.find("--roi"), std::string::npos);
}

TEST(GraspctlArgsTest, UploadMakeSceneBench) {
  ParseOutcome up = Parse({"upload", "scene.pcd", "--name", "s1"});
  ASSERT_TRUE(up.args) << up.message;
  EXPECT_EQ(up.args->upload.path, "scene.pcd");
  EXPECT_EQ(up.args->upload.name, "s1");
  ParseOutcome ms = Parse({"make-scene", "--out", "x.pcd", "--seed", "9"});
  ASSERT_TRUE(ms.args) << ms.message;
  EXPECT_EQ(ms.args->make_scene.seed, 9u);
  ParseOutcome b = Parse({"bench", "--example", "--clients", "4", "--duration-s", "2.5", "--json"});
  ASSERT_TRUE(b.args) << b.message;
  EXPECT_EQ(b.args->command, Command::kBench);
  EXPECT_EQ(b.args->bench.clients, 4);
  EXPECT_DOUBLE_EQ(b.args->bench.duration_s, 2.5);
  EXPECT_TRUE(b.args->bench.json);
  EXPECT_EQ(Parse({"bench", "--example", "--clients", "0"}).exit_code, 2);
}

TEST(ParseNumberListTest, AcceptsAndRejects) {
  std::string why;
  auto v = ParseNumberList("1,-2.5,3e-2", 3, 3, &why);
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, (std::vector<double>{1, -2.5, 0.03}));
  EXPECT_FALSE(ParseNumberList("1,,2", 1, 3, &why));
  EXPECT_FALSE(ParseNumberList("1,2,", 1, 3, &why));
  EXPECT_FALSE(ParseNumberList("1,2", 3, 3, &why));
  EXPECT_NE(why.find("expected 3"), std::string::npos);
  EXPECT_FALSE(ParseNumberList("1 ,2", 1, 3, &why));
  EXPECT_FALSE(ParseNumberList("inf", 1, 1, &why));
}

}  // namespace
}  // namespace graspd::graspctl
