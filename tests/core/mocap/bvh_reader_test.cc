// ReadBvh on both real data families (counts checked against an independent
// scan of each file) and on corrupt input: always INVALID_ARGUMENT, never a
// crash.
#include <sstream>

#include <gtest/gtest.h>

#include "core/mocap/bvh.h"
#include "tests/core/mocap/bvh_test_util.h"

namespace graspd {
namespace {

// What the file says, counted without the parser: ROOT + JOINT lines,
// CHANNELS totals, the Frames header and the number of data lines after
// "Frame Time".
struct FileCounts {
  std::size_t joints = 0, channels = 0, frames_header = 0, data_lines = 0;
};

FileCounts Scan(const std::string& text) {
  FileCounts c;
  std::istringstream in(text);
  std::string line;
  bool in_motion = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (in_motion) {
      ++c.data_lines;
    } else if (first == "ROOT" || first == "JOINT") {
      ++c.joints;
    } else if (first == "CHANNELS") {
      std::size_t n = 0;
      words >> n;
      c.channels += n;
    } else if (first == "Frames:") {
      words >> c.frames_header;
    } else if (first == "Frame") {
      in_motion = true;
    }
  }
  return c;
}

void ExpectMatchesScan(const std::filesystem::path& path, std::size_t joints) {
  const std::string text = testing::ReadFileBytes(path);
  const Result<BvhMotion> r = ReadBvh(text, path.filename().string());
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  const FileCounts c = Scan(text);
  EXPECT_EQ(r->joints.size(), joints) << path;
  EXPECT_EQ(r->joints.size(), c.joints) << path;
  EXPECT_EQ(r->channels_per_frame, c.channels) << path;
  EXPECT_EQ(r->declared_frames, c.frames_header) << path;
  EXPECT_EQ(r->num_frames, c.data_lines) << path;
  EXPECT_EQ(r->values.size(), r->num_frames * r->channels_per_frame);
  EXPECT_EQ(r->joints[0].parent, -1);
  for (std::size_t j = 1; j < r->joints.size(); ++j) {
    EXPECT_LT(r->joints[j].parent, static_cast<int>(j));  // parents come first
    EXPECT_GE(r->joints[j].parent, 0);
  }
}

TEST(BvhReaderTest, LeapMotionFilesParseWithTheirCounts) {
  for (const char* name :
       {"clenching.bvh", "fingers-ok.bvh", "gesture-circle.bvh", "gesture-pointing.bvh",
        "gesture-swiping.bvh", "gesture-typing.bvh", "handiness.bvh", "hello-world.bvh",
        "indexical.bvh", "middling.bvh", "test.bvh", "thumbelina.bvh"}) {
    SCOPED_TRACE(name);
    const auto path = testing::LeapBvh(name);
    GRASPD_REQUIRE_DATA(path);
    ExpectMatchesScan(path, 17);  // forearm, hand, 5 fingers x 3
  }
  const Result<BvhMotion> test = ReadBvh(testing::ReadFileBytes(testing::LeapBvh("test.bvh")));
  ASSERT_TRUE(test.ok());
  // The Leap exporter writes Frames + 1 rows, the first a rest pose of zeros.
  EXPECT_EQ(test->declared_frames, 194u);
  EXPECT_EQ(test->num_frames, 195u);
  for (std::size_t c = 0; c < test->channels_per_frame; ++c) EXPECT_EQ(test->values[c], 0.0);
  EXPECT_DOUBLE_EQ(test->frame_time_s, 0.027);
  EXPECT_EQ(test->joints[0].name, "rForeArm");
  EXPECT_EQ(test->joints[0].offset, Eigen::Vector3d(0, 0, 20));
  EXPECT_EQ(test->joints[0].channels.front(), BvhChannel::kXposition);
  EXPECT_EQ(test->joints[0].channels[3], BvhChannel::kZrotation);
  // Frame 1, first value: -22.09.
  EXPECT_DOUBLE_EQ(test->values[test->channels_per_frame], -22.09);
}

TEST(BvhReaderTest, ManipNetHandsAndCupParseWithTheirCounts) {
  for (const char* name : {"rightHand.bvh", "leftHand.bvh"}) {
    SCOPED_TRACE(name);
    GRASPD_REQUIRE_DATA(testing::ManipNet(name));
    ExpectMatchesScan(testing::ManipNet(name), 17);  // wrist, thumb x 4, 4 fingers x 3
  }
  GRASPD_REQUIRE_DATA(testing::ManipNet("cup1.bvh"));
  ExpectMatchesScan(testing::ManipNet("cup1.bvh"), 1);
  const Result<BvhMotion> cup = ReadBvh(testing::ReadFileBytes(testing::ManipNet("cup1.bvh")));
  ASSERT_TRUE(cup.ok());
  EXPECT_EQ(cup->num_frames, 4000u);
  EXPECT_EQ(cup->declared_frames, 4000u);
  EXPECT_NEAR(cup->frame_time_s, 1.0 / 120, 1e-6);
  ASSERT_TRUE(cup->joints[0].end_site.has_value());
  EXPECT_EQ(*cup->joints[0].end_site, Eigen::Vector3d::Zero());
}

TEST(BvhReaderTest, HandMadeFileKeepsStructure) {
  const Result<BvhMotion> r = ReadBvh(testing::kTwoJointBvh);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->joints.size(), 2u);
  EXPECT_EQ(r->joints[1].name, "b");
  EXPECT_EQ(r->joints[1].parent, 0);
  EXPECT_EQ(r->joints[1].first_channel, 6u);
  EXPECT_FALSE(r->joints[0].end_site.has_value());
  EXPECT_EQ(*r->joints[1].end_site, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(r->channels_per_frame, 9u);
  EXPECT_EQ(r->num_frames, 3u);
  EXPECT_DOUBLE_EQ(r->values[9], 10.0);
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(BvhReaderTest, OneWholeExtraRowIsKept) {
  const Result<BvhMotion> r = ReadBvh(Replace(testing::kTwoJointBvh, "Frames: 3", "Frames: 2"));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->declared_frames, 2u);
  EXPECT_EQ(r->num_frames, 3u);
  EXPECT_EQ(r->values.size(), 27u);
}

void ExpectInvalid(const std::string& text, const std::string& why_contains) {
  const Result<BvhMotion> r = ReadBvh(text, "glove_bvh");
  ASSERT_FALSE(r.ok()) << "accepted: " << text.substr(0, 200);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(r.error().field, "glove_bvh");
  EXPECT_NE(r.error().message.find(why_contains), std::string::npos) << r.error().message;
}

TEST(BvhReaderTest, CorruptFilesAreInvalidArgument) {
  const std::string good = testing::kTwoJointBvh;
  ExpectInvalid("", "empty");
  ExpectInvalid("not a bvh", "HIERARCHY");
  ExpectInvalid(good.substr(0, good.find("MOTION")), "MOTION");
  ExpectInvalid(good.substr(0, good.rfind("0 0 0 0 0 0") - 1), "truncated");
  ExpectInvalid(Replace(good, "CHANNELS 3 Zrotation Xrotation Yrotation",
                        "CHANNELS 4 Zrotation Xrotation Yrotation"),
                "lists only 3");
  ExpectInvalid(Replace(good, "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation"), "lists only 0");
  ExpectInvalid(Replace(good, "CHANNELS 3 Zrotation Xrotation", "CHANNELS 3 Zrotation Zrotation"),
                "twice");
  ExpectInvalid(Replace(good, "CHANNELS 6", "CHANNELS 7"), "0 to 6");
  ExpectInvalid(Replace(good, "10 0 0 90", "10 zero 0 90"), "line 20: expected a finite number");
  ExpectInvalid(Replace(good, "10 0 0 90", "10 nan 0 90"), "finite");
  ExpectInvalid(Replace(good, "OFFSET 0 2 0", "OFFSET 0 2"), "finite number");
  ExpectInvalid(Replace(good, "Frames: 3", "Frames: 4"), "truncated");
  ExpectInvalid(Replace(good, "Frames: 3", "Frames: 1"), "more values");
  ExpectInvalid(good + " 7", "not a whole extra row");
  ExpectInvalid(Replace(good, "Frames: 3", "Frames: -1"), "Frames");
  ExpectInvalid(Replace(good, "Frames: 3", "Frames: 99999999999"), "Frames");
  ExpectInvalid(Replace(good, "Frames: 3", "Frames: 9000000"), "do not fit");
  ExpectInvalid(Replace(good, "Frame Time: 0.5", "Frame Time: 0"), "Frame Time");
  ExpectInvalid(Replace(good, "0 90 0\n", "0 90\n"), "truncated");  // a row one value short
  ExpectInvalid(Replace(good, "  }\n}", "  }\n"), "expected JOINT");
  ExpectInvalid(Replace(good, "    End Site", "    End Site\n    { OFFSET 0 0 1 }\n    End Site"),
                "second End Site");
}

TEST(BvhReaderTest, DeepNestingAndEveryPrefixNeverCrash) {
  std::string deep = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 5000; ++i) deep += "JOINT j\n{\nOFFSET 0 0 0\n";
  ExpectInvalid(deep, "nested too deeply");

  const std::string good = testing::kTwoJointBvh;
  for (std::size_t n = 0; n < good.size(); ++n) {
    const Result<BvhMotion> r = ReadBvh(good.substr(0, n));
    if (r.ok()) {
      // Only a cut inside the last number can still parse ("0" of "0\n").
      EXPECT_GE(n, good.size() - 2);
    } else {
      EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    }
  }
}

}  // namespace
}  // namespace graspd
