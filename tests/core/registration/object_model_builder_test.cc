#include "core/registration/object_model_builder.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

// ObjectModelBuilder on a synthetic object with known offsets; the real-data
// behaviour is in object_model_builder_rgbd_test.cc.

namespace graspd {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- synthetic object: an asymmetric bracket (three unequal plates and a ball), 3 mm grid

PointCloud Bracket(const Pose& X_WO = Pose::Identity()) {
  std::vector<Eigen::Vector3f> p_O;
  constexpr float kStep = 0.003f;
  for (float a = 0; a <= 0.20f; a += kStep) {
    for (float b = 0; b <= 0.12f; b += kStep) p_O.emplace_back(a, b, 0.0f);  // base
    for (float b = 0; b <= 0.08f; b += kStep) p_O.emplace_back(a, 0.0f, b);  // back
  }
  for (float a = 0; a <= 0.12f; a += kStep) {
    for (float b = 0; b <= 0.15f; b += kStep) p_O.emplace_back(0.0f, a, b);  // side
  }
  for (float u = 0; u < 2 * kPi; u += 0.1f) {
    for (float v = 0.1f; v < kPi; v += 0.1f) {
      p_O.emplace_back(0.14f + 0.025f * std::sin(v) * std::cos(u),
                       0.07f + 0.025f * std::sin(v) * std::sin(u), 0.03f + 0.025f * std::cos(v));
    }
  }
  const Eigen::Isometry3f X = X_WO.cast<float>();
  for (Eigen::Vector3f& p : p_O) p = X * p;
  return PointCloud::Unorganized(std::move(p_O), "W");
}

Pose Offset(double deg, const Eigen::Vector3d& shift_m) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(deg * kPi / 180.0, Eigen::Vector3d(1, 2, 3).normalized())
                   .toRotationMatrix();
  X.translation() = shift_m;
  return X;
}

TEST(ObjectModelBuilderTest, SmallOffsetIsCorrected) {
  ObjectModelBuilder builder;
  const Result<ModelUpdate> first = builder.AddView(Bracket());
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->status, ViewStatus::kInitialized);
  EXPECT_STREQ(ViewStatusName(first->status), "initialized");
  // Turned by 3 degrees about a point near the bracket and shifted by 1.5 cm.
  const Pose X_offset = Offset(3.0, Eigen::Vector3d(0.01, -0.005, 0.01));
  const Result<ModelUpdate> second = builder.AddView(Bracket(X_offset));
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->status, ViewStatus::kAccepted) << second->reason;
  EXPECT_GT(second->overlap, 0.95);
  EXPECT_LT(second->fitness_m, 0.002);
  EXPECT_NEAR(second->rotation_deg, 3.0, 0.3);
  // The correction undoes the offset: corrected view points land where they belong.
  const Pose X_residual = second->X_WV_correction * X_offset;
  const Eigen::Vector3d p(0.2, 0.12, 0.0);
  EXPECT_LT((X_residual * p - p).norm(), 0.002);
  // The same surfaces, mostly the same voxels: the model barely grows.
  EXPECT_LT(second->model_points, first->model_points * 13 / 10);  // 2x if merged uncorrected
  EXPECT_EQ(second->views_in_model, 2u);
  // The collision box holds the bracket.
  EXPECT_NEAR(second->collision_box_W.size_m.maxCoeff(), 0.2 * std::sqrt(1.0 + 0.6 * 0.6), 0.05);
}

TEST(ObjectModelBuilderTest, LargeOffsetIsRejectedAndTheModelKept) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const std::size_t before = builder.model().size();
  // 8 cm: beyond max_translation_m (5 cm), within the search (20 cm).
  const Result<ModelUpdate> shifted = builder.AddView(Bracket(Offset(0.0, {0.05, 0.05, 0.04})));
  ASSERT_TRUE(shifted.ok());
  EXPECT_EQ(shifted->status, ViewStatus::kRejected);
  EXPECT_NE(shifted->reason.find("max_translation_m"), std::string::npos) << shifted->reason;
  EXPECT_NEAR(shifted->translation_m, std::sqrt(0.05 * 0.05 * 2 + 0.04 * 0.04), 0.005);
  EXPECT_EQ(builder.model().size(), before);

  const Result<ModelUpdate> turned = builder.AddView(Bracket(Offset(20.0, {0.0, 0.0, 0.0})));
  ASSERT_TRUE(turned.ok());
  EXPECT_EQ(turned->status, ViewStatus::kRejected);
  EXPECT_NE(turned->reason.find("max_rotation_deg"), std::string::npos) << turned->reason;
  EXPECT_EQ(builder.model().size(), before);
}

TEST(ObjectModelBuilderTest, FarAwayViewRestartsTheModel) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const Result<ModelUpdate> moved = builder.AddView(Bracket(Offset(0.0, {1.0, 0.0, 0.0})));
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved->status, ViewStatus::kRestarted);
  EXPECT_NE(moved->reason.find("restart_overlap"), std::string::npos) << moved->reason;
  EXPECT_EQ(moved->views_in_model, 1u);
  EXPECT_NEAR(moved->centroid_W.x(), 1.0 + 0.08, 0.05);
}

TEST(ObjectModelBuilderTest, RepeatedRejectionsRestart) {
  ObjectModelConfig config;
  config.restart_after_rejections = 2;
  ObjectModelBuilder builder(config);
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const PointCloud shifted = Bracket(Offset(0.0, {0.05, 0.05, 0.04}));
  const Result<ModelUpdate> first = builder.AddView(shifted);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->status, ViewStatus::kRejected);
  const Result<ModelUpdate> second = builder.AddView(shifted);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->status, ViewStatus::kRestarted);
  EXPECT_NE(second->reason.find("restart_after_rejections"), std::string::npos) << second->reason;
  // The model is now the shifted view: it matches exactly.
  const Result<ModelUpdate> third = builder.AddView(shifted);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(third->status, ViewStatus::kAccepted) << third->reason;
  EXPECT_EQ(third->views_in_model, 2u);
}

TEST(ObjectModelBuilderTest, ModelStaysWithinMaxPoints) {
  ObjectModelConfig config;
  config.max_model_points = 500;
  ObjectModelBuilder builder(config);
  const Result<ModelUpdate> u = builder.AddView(Bracket());
  ASSERT_TRUE(u.ok());
  EXPECT_LE(u->model_points, 500u);
  EXPECT_GT(u->model_points, 100u);
  const Result<ModelUpdate> again = builder.AddView(Bracket(Offset(1.0, {0.003, 0.0, 0.0})));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->status, ViewStatus::kAccepted) << again->reason;
  EXPECT_LE(builder.model().size(), 500u);
}

TEST(ObjectModelBuilderTest, GicpAlsoCorrectsASmallOffset) {
  ObjectModelConfig config;
  config.use_gicp = true;
  ObjectModelBuilder builder(config);
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const Pose X_offset = Offset(2.0, Eigen::Vector3d(0.008, 0.0, -0.005));
  const Result<ModelUpdate> u = builder.AddView(Bracket(X_offset));
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->status, ViewStatus::kAccepted) << u->reason;
  const Eigen::Vector3d p(0.2, 0.12, 0.0);
  EXPECT_LT((u->X_WV_correction * X_offset * p - p).norm(), 0.003);
}

TEST(ObjectModelBuilderTest, BadInputIsRejectedAndTheModelKept) {
  ObjectModelBuilder builder;
  ASSERT_TRUE(builder.AddView(Bracket()).ok());
  const std::size_t before = builder.model().size();

  PointCloud inconsistent = Bracket();
  inconsistent.width = 7;
  Result<ModelUpdate> u = builder.AddView(inconsistent, "views[3]");
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(u.error().field, "views[3]");

  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> few(50, Eigen::Vector3f(nan, 0, 0));
  for (int i = 0; i < 9; ++i) few[i] = Eigen::Vector3f(0.01f * i, 0, 0);
  u = builder.AddView(PointCloud::Unorganized(few));
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().field, "view");
  EXPECT_NE(u.error().message.find("9 finite points"), std::string::npos) << u.error().message;
  EXPECT_EQ(builder.model().size(), before);

  builder.Reset();
  EXPECT_TRUE(builder.model().empty());
  u = builder.AddView(Bracket());
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->status, ViewStatus::kInitialized);
}

TEST(ObjectModelBuilderTest, InvalidConfigNamesTheMember) {
  ObjectModelConfig config;
  config.voxel_size_m = 0.0;
  ObjectModelBuilder builder(config);
  const Result<ModelUpdate> u = builder.AddView(Bracket());
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().field, "config.voxel_size_m");

  const auto field_of = [](ObjectModelConfig c) {
    const MaybeError e = ValidateObjectModelConfig(c);
    return e ? e->field : std::string();
  };
  ObjectModelConfig c;
  EXPECT_EQ(field_of(c), "");
  c.restart_overlap = 0.5;  // above min_overlap
  EXPECT_EQ(field_of(c), "restart_overlap");
  c = {};
  c.search_distance_m = 0.01;  // below max_correspondence_m
  EXPECT_EQ(field_of(c), "search_distance_m");
  c = {};
  c.max_rotation_deg = 200.0;
  EXPECT_EQ(field_of(c), "max_rotation_deg");
  c = {};
  c.min_agreement = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(c), "min_agreement");
  c = {};
  c.restart_after_rejections = 0;
  EXPECT_EQ(field_of(c), "restart_after_rejections");
}

}  // namespace
}  // namespace graspd
