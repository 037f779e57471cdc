// GloveTrack: interpolation to frame times, coverage, and time-order errors.
#include "core/pipelines/demonstration/glove_track.h"

#include <gtest/gtest.h>

namespace graspd::server {
namespace {

std::vector<Eigen::Vector3d> Tip(double x) { return {Eigen::Vector3d(x, 2 * x, -x)}; }

TEST(GloveTrackTest, InterpolatesLinearlyBetweenSamples) {
  GloveTrack track(1);
  ASSERT_FALSE(track.Add(1.0, Tip(0.0)));
  ASSERT_FALSE(track.Add(2.0, Tip(1.0)));
  EXPECT_TRUE(track.Covers(1.5));
  EXPECT_TRUE(track.Covers(2.0));
  EXPECT_FALSE(track.Covers(2.1));
  auto mid = track.At(1.25);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR((*mid)[0].x(), 0.25, 1e-12);
  EXPECT_NEAR((*mid)[0].y(), 0.5, 1e-12);
  EXPECT_EQ(track.At(2.0).value()[0].x(), 1.0);
  EXPECT_FALSE(track.At(0.5).has_value());  // before the first sample: no glove data
  EXPECT_FALSE(track.At(2.5).has_value());
}

TEST(GloveTrackTest, DropBeforeKeepsTheBracketingSample) {
  GloveTrack track(1);
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(track.Add(i, Tip(i)));
  track.DropBefore(2.5);
  EXPECT_NEAR(track.At(2.5).value()[0].x(), 2.5, 1e-12);
  EXPECT_FALSE(track.At(1.5).has_value());
}

TEST(GloveTrackTest, RejectsOutOfOrderAndMalformedSamples) {
  GloveTrack track(1);
  ASSERT_FALSE(track.Add(1.0, Tip(0)));
  MaybeError e = track.Add(0.5, Tip(0));
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(e->field, "glove_sample.timestamp_s");
  e = track.Add(1.0, Tip(0));
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "glove_sample.timestamp_s");
  e = track.Add(2.0, {});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "glove_sample.fingertips_m");
  e = track.Add(2.0, {Eigen::Vector3d(NAN, 0, 0)});
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "glove_sample.fingertips_m[0]");
  EXPECT_FALSE(track.Add(2.0, Tip(1)));  // the rejected ones changed nothing
}

}  // namespace
}  // namespace graspd::server
