// DemonstrationSession's buffers: glove samples that no frame has used yet are
// bounded by demonstration.max_pending_glove_samples (a glove streaming without
// frames cannot grow the session without end), and frames using them free them.
#include "core/pipelines/demonstration/demonstration_pipeline.h"

#include <gtest/gtest.h>

namespace graspd {
namespace {

DemonstrationSession MocapSession(std::uint64_t max_pending_glove_samples) {
  SessionSetup setup;
  setup.source = PoseSourceKind::kMocap;
  SessionPart part;
  part.name = "cube";
  part.marker_id = 3;
  part.p_PM = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.05f, 0, 0),
               Eigen::Vector3f(0, 0.05f, 0)};
  part.surface_area_m2 = 0.01;
  setup.parts.push_back(part);
  setup.glove = SessionGlove{11, Pose::Identity(), {"thumb"}};
  DemonstrationLimits limits;
  limits.max_pending_glove_samples = max_pending_glove_samples;
  return DemonstrationSession::Create(std::move(setup), limits).value();
}

std::vector<Eigen::Vector3d> Tip() { return {Eigen::Vector3d(0.01, 0.01, 0)}; }

TEST(DemonstrationSessionTest, GloveSamplesWithoutFramesAreBounded) {
  DemonstrationSession session = MocapSession(3);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(session.AddGloveSample(k * 0.1, Tip()).ok());
  Result<std::vector<ProcessedFrame>> fourth = session.AddGloveSample(0.3, Tip());
  ASSERT_FALSE(fourth.ok());
  EXPECT_EQ(fourth.error().code, ErrorCode::kResourceExhausted) << fourth.error().ToString();
  EXPECT_EQ(fourth.error().field, "glove_sample");
  EXPECT_NE(fourth.error().message.find("demonstration.max_pending_glove_samples"),
            std::string::npos)
      << fourth.error().message;
}

TEST(DemonstrationSessionTest, FramesFreeTheGloveSamplesTheyNoLongerNeed) {
  DemonstrationSession session = MocapSession(3);
  for (int k = 0; k < 100; ++k) {
    const double t = k * 0.1;
    ASSERT_TRUE(session.AddGloveSample(t, Tip()).ok()) << "sample " << k;
    Result<std::vector<ProcessedFrame>> done =
        session.AddPoses(t, {Pose::Identity()}, std::nullopt);
    ASSERT_TRUE(done.ok()) << done.error().ToString();
    EXPECT_EQ(done->size(), 1u);
  }
}

}  // namespace
}  // namespace graspd
