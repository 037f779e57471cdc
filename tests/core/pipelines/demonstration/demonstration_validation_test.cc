// Every rejected input names its field, and a rejected frame changes nothing.
#include <limits>

#include <gtest/gtest.h>

#include "core/pipelines/demonstration/demonstration_analyzer.h"
#include "tests/core/demonstration/demonstration_test_util.h"

namespace graspd {
namespace {

const std::vector<Eigen::Vector3f> kPoints = testing::PlaneGrid(0.01f, 0.001f);
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string SetupErrorField(std::vector<DemonstrationPart> parts, std::vector<std::string> fingers,
                            DemonstrationConfig config = {}) {
  auto a = DemonstrationAnalyzer::Create(std::move(parts), std::move(fingers), config);
  if (a.ok()) return "<ok>";
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  return a.error().field;
}

TEST(DemonstrationValidationTest, SetupErrorsNameTheField) {
  EXPECT_EQ(SetupErrorField({}, {}), "parts");
  EXPECT_EQ(SetupErrorField({{"a", {}, 0}}, {}), "parts[0].p_PM");
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}, {"b", {{0, kNaN, 0}}, 0}}, {}), "parts[1].p_PM");
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}, {"a", kPoints, 0}}, {}), "parts[1].name");
  EXPECT_EQ(SetupErrorField({{"", kPoints, 0}}, {}), "parts[0].name");
  EXPECT_EQ(SetupErrorField({{"a", kPoints, -1}}, {}), "parts[0].surface_area_m2");
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}}, {"thumb", "thumb"}), "finger_names[1]");
  DemonstrationConfig config;
  config.grasp_radius_m = 0;
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}}, {}, config), "config.grasp_radius_m");
  config = {};
  config.contact_radius_m = -0.001;
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}}, {}, config), "config.contact_radius_m");
  config.contact_radius_m = kNaN;
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}}, {}, config), "config.contact_radius_m");
  EXPECT_EQ(SetupErrorField({{"a", kPoints, 0}}, {"thumb"}), "<ok>");
}

TEST(DemonstrationValidationTest, FrameErrorsNameTheFieldAndChangeNothing) {
  auto created = DemonstrationAnalyzer::Create({{"a", kPoints, 0}, {"b", kPoints, 0}},
                                               {"thumb", "index", "middle"}, {});
  ASSERT_TRUE(created.ok());
  DemonstrationAnalyzer analyzer = std::move(created).value();
  const Pose X = Pose::Identity();
  const std::vector<Eigen::Vector3d> tips(3, Eigen::Vector3d::Zero());
  ASSERT_TRUE(analyzer.AddFrame(1.5, {X, X}, tips).ok());
  const DemonstrationResult before = analyzer.Result();

  auto expect_field = [&](double t, std::vector<std::optional<Pose>> poses,
                          std::optional<std::vector<Eigen::Vector3d>> p_CF,
                          const std::string& field) -> std::string {
    auto r = analyzer.AddFrame(t, poses, p_CF);
    if (r.ok()) {
      ADD_FAILURE() << "accepted a frame that should fail on " << field;
      return "";
    }
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(r.error().field, field);
    return r.error().message;
  };
  EXPECT_EQ(expect_field(1.2, {X, X}, tips, "frames.t_s"), "1.2 before previous 1.5");
  expect_field(kNaN, {X, X}, tips, "frames.t_s");
  expect_field(2.0, {X}, tips, "frames.X_CP");
  Pose bad = X;
  bad.translation().x() = kNaN;
  expect_field(2.0, {X, bad}, tips, "frames.X_CP[1]");
  Pose scaled = X;
  scaled.linear() *= 2.0;
  expect_field(2.0, {scaled, X}, tips, "frames.X_CP[0]");
  Pose mirrored = X;
  mirrored.linear()(2, 2) = -1.0;
  expect_field(2.0, {mirrored, X}, tips, "frames.X_CP[0]");
  expect_field(2.0, {X, X}, std::vector<Eigen::Vector3d>(2, Eigen::Vector3d::Zero()),
               "frames.p_CF");
  std::vector<Eigen::Vector3d> nan_tip = tips;
  nan_tip[2].y() = kNaN;
  expect_field(2.0, {X, X}, nan_tip, "frames.p_CF[2]");

  const DemonstrationResult after = analyzer.Result();
  EXPECT_EQ(after.frames, before.frames);
  EXPECT_EQ(after.parts[0].grasp_count, before.parts[0].grasp_count);
  EXPECT_EQ(after.parts[0].trajectory.size(), before.parts[0].trajectory.size());
  EXPECT_EQ(after.fingertips.size(), before.fingertips.size());
  // Equal times are allowed (two streams may stamp the same instant).
  EXPECT_TRUE(analyzer.AddFrame(1.5, {X, std::nullopt}, std::nullopt).ok());
}

}  // namespace
}  // namespace graspd
