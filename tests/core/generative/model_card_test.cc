#include "core/generative/model_card.h"

#include <gtest/gtest.h>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(ModelCardTest, ReadsTheShippedCard) {
  auto card = LoadModelCard(
      graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml"));
  ASSERT_TRUE(card.ok()) << card.error().ToString();
  EXPECT_EQ(card->name, "grconvnet3_cornell_rgbd_ch16");
  EXPECT_EQ(card->input_width_px, 224);
  ASSERT_EQ(card->channels.size(), 4u);
  EXPECT_EQ(card->channels[0], InputChannel::kDepth);
  EXPECT_TRUE(card->NeedsColour());
  EXPECT_EQ(card->quality_output, "pos");
  EXPECT_DOUBLE_EQ(card->width_scale_px, 150.0);
  EXPECT_EQ(card->angle_convention, AngleConvention::kImageYUp);
  EXPECT_EQ(card->peak_min_distance_px, 20);
}

TEST(ModelCardTest, NamesTheBadKey) {
  const std::string base =
      "name: m\ninput: {name: in, width: 300, height: 300, channels: [depth]}\n"
      "outputs: {quality: q, cos2theta: c, sin2theta: s, width: w, width_scale_px: 150}\n";
  auto ok = ParseModelCard(base);
  ASSERT_TRUE(ok.ok()) << ok.error().ToString();  // NOLINT
  EXPECT_FALSE(ok->NeedsColour());
  struct Case {
    std::string text, key;
  } cases[] = {
      {"name: m\n", "input"},
      {base + "postprocess: {peak_min_distance_px: x}\n", "postprocess.peak_min_distance_px"},
      {"name: m\ninput: {name: in, width: 300, height: 300, channels: [depth, alpha]}\n"
       "outputs: {quality: q, cos2theta: c, sin2theta: s, width: w, width_scale_px: 1}\n",
       "input.channels"},
      {"name: m\ninput: {name: in, width: 300, height: 300, channels: [depth]}\n"
       "outputs: {quality: q, cos2theta: c, sin2theta: s, width_scale_px: 1}\n",
       "outputs.width"},
      {base + "outputs2: 1\nnormalisation: {depth_clip_m: 0}\n", "normalisation.depth_clip_m"},
      {"[1, 2]", "mapping"},
  };
  for (const Case& c : cases) {
    auto r = ParseModelCard(c.text);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().code, ErrorCode::kFailedPrecondition);
    EXPECT_EQ(r.error().field, "generative.card_path");
    EXPECT_NE(r.error().message.find(c.key), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace graspd
