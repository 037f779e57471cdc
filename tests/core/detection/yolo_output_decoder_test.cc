// YOLO row decoding on hand-written rows: confidence rules, box units,
// resize/letterbox mapping back to image pixels, clipping, and per-class NMS.
#include "core/detection/yolo_output_decoder.h"

#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace graspd::detection_internal {
namespace {

// One row: cx, cy, w, h, objectness, then `scores`.
std::vector<float> Row(float cx, float cy, float w, float h, float objectness,
                       std::vector<float> scores) {
  std::vector<float> row{cx, cy, w, h, objectness};
  row.insert(row.end(), scores.begin(), scores.end());
  return row;
}

std::vector<Candidate> Decode(const std::vector<std::vector<float>>& rows,
                              const DecodeOptions& options, const InputMapping& mapping) {
  std::vector<float> flat;
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  const int cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  std::vector<Candidate> out;
  DecodeYoloRows(YoloRows{flat.data(), static_cast<int>(rows.size()), cols}, options, mapping, out);
  return out;
}

void ExpectBox(const ImageBox& b, int x, int y, int w, int h) {
  EXPECT_EQ(b.x, x);
  EXPECT_EQ(b.y, y);
  EXPECT_EQ(b.width, w);
  EXPECT_EQ(b.height, h);
}

TEST(YoloOutputDecoderTest, ConfidenceIsObjectnessTimesBestClassUnlessAlreadyMultiplied) {
  const InputMapping same = ResizeMapping(100, 100, 100, 100);
  DecodeOptions raw;
  raw.confidence_threshold = 0.3f;
  const auto rows = std::vector{Row(0.5f, 0.5f, 0.2f, 0.2f, 0.8f, {0.1f, 0.5f, 0.2f}),
                                Row(0.5f, 0.5f, 0.2f, 0.2f, 0.5f, {0.1f, 0.5f, 0.2f})};
  const auto a = Decode(rows, raw, same);
  ASSERT_EQ(a.size(), 1u);  // 0.8 * 0.5 = 0.4 passes, 0.5 * 0.5 = 0.25 does not
  EXPECT_EQ(a[0].class_id, 1);
  EXPECT_FLOAT_EQ(a[0].confidence, 0.4f);

  DecodeOptions darknet = raw;
  darknet.class_scores_include_objectness = true;
  const auto b = Decode(rows, darknet, same);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_FLOAT_EQ(b[0].confidence, 0.5f);
}

TEST(YoloOutputDecoderTest, ResizeMapsNormalizedBoxesBackPerAxis) {
  // 640x480 stretched to 320x320: x scale 0.5, y scale 2/3.
  const InputMapping m = ResizeMapping(640, 480, 320, 320);
  DecodeOptions o;
  o.class_scores_include_objectness = true;
  const auto c = Decode({Row(0.5f, 0.5f, 0.25f, 0.5f, 1.0f, {0.9f})}, o, m);
  ASSERT_EQ(c.size(), 1u);
  ExpectBox(c[0].box, 240, 120, 160, 240);
}

TEST(YoloOutputDecoderTest, LetterboxRemovesPaddingAndUsesOneScale) {
  // 640x480 into 320x320: scale 0.5, image 320x240 with 40 px bars above and below.
  const InputMapping m = LetterboxMapping(640, 480, 320, 320);
  EXPECT_EQ(m.resized_width_px, 320);
  EXPECT_EQ(m.resized_height_px, 240);
  EXPECT_EQ(m.pad_x_px, 0);
  EXPECT_EQ(m.pad_y_px, 40);
  DecodeOptions o;
  o.class_scores_include_objectness = true;
  o.units = BoxUnits::kNetworkPixels;
  // A box at network (160, 160), 80x60 → image centre (320, 240), 160x120.
  const auto c = Decode({Row(160.0f, 160.0f, 80.0f, 60.0f, 1.0f, {0.9f})}, o, m);
  ASSERT_EQ(c.size(), 1u);
  ExpectBox(c[0].box, 240, 180, 160, 120);
}

TEST(YoloOutputDecoderTest, AutoUnitsTellFractionsFromPixels) {
  const InputMapping m = ResizeMapping(320, 320, 320, 320);
  DecodeOptions o;
  o.units = BoxUnits::kAuto;
  const auto fractions = Decode({Row(0.5f, 0.5f, 0.1f, 0.1f, 1.0f, {1.0f})}, o, m);
  ASSERT_EQ(fractions.size(), 1u);
  ExpectBox(fractions[0].box, 144, 144, 32, 32);
  const auto pixels = Decode(
      {Row(0.5f, 0.5f, 0.1f, 0.1f, 1.0f, {1.0f}), Row(100.0f, 50.0f, 20.0f, 10.0f, 1.0f, {1.0f})},
      o, m);
  ASSERT_EQ(pixels.size(), 2u);
  ExpectBox(pixels[0].box, 0, 0, 1, 1);  // now a sub-pixel box at the corner, rounded outward
  ExpectBox(pixels[1].box, 90, 45, 20, 10);
}

TEST(YoloOutputDecoderTest, BoxesAreClippedAndVanishingOrNonFiniteRowsDropped) {
  const InputMapping m = ResizeMapping(100, 50, 100, 50);
  DecodeOptions o;
  o.class_scores_include_objectness = true;
  o.units = BoxUnits::kNetworkPixels;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto c = Decode({Row(95.0f, 5.0f, 20.0f, 20.0f, 1.0f, {0.9f}),    // over the corner
                         Row(150.0f, 25.0f, 10.0f, 10.0f, 1.0f, {0.9f}),  // outside
                         Row(nan, 25.0f, 10.0f, 10.0f, 1.0f, {0.9f}),     // NaN
                         Row(50.0f, 25.0f, 10.0f, 10.0f, 1.0f, {nan})},   // NaN score
                        o, m);
  ASSERT_EQ(c.size(), 1u);
  ExpectBox(c[0].box, 85, 0, 15, 15);
}

TEST(YoloOutputDecoderTest, TooFewColumnsDecodeNothing) {
  const std::vector<float> five{0.5f, 0.5f, 0.1f, 0.1f, 1.0f};
  std::vector<Candidate> out;
  DecodeYoloRows(YoloRows{five.data(), 1, 5}, DecodeOptions{}, ResizeMapping(10, 10, 10, 10), out);
  EXPECT_TRUE(out.empty());
}

TEST(YoloOutputDecoderTest, NmsSuppressesWithinAClassOnlyAndSortsByConfidence) {
  const std::vector<Candidate> in{
      {0, 0.6f, ImageBox{0, 0, 100, 100}},   // kept
      {0, 0.5f, ImageBox{5, 5, 100, 100}},   // overlaps the first: suppressed
      {1, 0.7f, ImageBox{5, 5, 100, 100}},   // other class: kept
      {0, 0.9f, ImageBox{300, 0, 50, 50}}};  // far away: kept
  const auto kept = SuppressPerClass(in, 0.45f);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_FLOAT_EQ(kept[0].confidence, 0.9f);
  EXPECT_EQ(kept[1].class_id, 1);
  EXPECT_FLOAT_EQ(kept[2].confidence, 0.6f);
  EXPECT_EQ(SuppressPerClass(in, 1.0f).size(), 4u);  // IoU 1 suppresses nothing but duplicates
  EXPECT_TRUE(SuppressPerClass({}, 0.45f).empty());
}

}  // namespace
}  // namespace graspd::detection_internal
