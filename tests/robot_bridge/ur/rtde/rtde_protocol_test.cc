#include "robot_bridge/ur/rtde/rtde_protocol.h"

#include <gtest/gtest.h>

namespace graspd::ur::rtde {
namespace {

std::vector<std::uint8_t> Bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

TEST(RtdeProtocolTest, PackageHeaderIsBigEndianSizeIncludingHeaderThenType) {
  const std::vector<std::uint8_t> package =
      EncodePackage(PackageType::kRequestProtocolVersion, EncodeProtocolVersionRequest(2));
  EXPECT_EQ(package, Bytes({0x00, 0x05, 'V', 0x00, 0x02}));
}

TEST(RtdeProtocolTest, ParserJoinsPackagesSplitByteByByte) {
  const auto a =
      EncodePackage(PackageType::kGetUrControlVersion, EncodeControllerVersion({5, 11, 1, 108318}));
  PackageParser parser;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    parser.Feed(std::span<const std::uint8_t>(&a[i], 1));
    auto next = parser.Next();
    ASSERT_TRUE(next.ok());
    EXPECT_FALSE(next->has_value()) << "complete after " << i + 1 << " of " << a.size();
  }
  parser.Feed(std::span<const std::uint8_t>(&a.back(), 1));
  auto next = parser.Next();
  ASSERT_TRUE(next.ok());
  ASSERT_TRUE(next->has_value());
  EXPECT_EQ((*next)->type, PackageType::kGetUrControlVersion);
  auto version = DecodeControllerVersion((*next)->payload);
  ASSERT_TRUE(version.ok());
  EXPECT_EQ(version->ToString(), "5.11.1.108318");
  EXPECT_EQ(parser.buffered(), 0u);
}

TEST(RtdeProtocolTest, ParserSplitsMergedPackagesAndKeepsATrailingFragment) {
  std::vector<std::uint8_t> stream;
  for (std::uint8_t accepted : {1, 0, 1}) {
    auto p = EncodePackage(PackageType::kStart, EncodeAccepted(accepted != 0));
    stream.insert(stream.end(), p.begin(), p.end());
  }
  auto tail = EncodePackage(PackageType::kPause, EncodeAccepted(true));
  stream.insert(stream.end(), tail.begin(), tail.begin() + 2);
  PackageParser parser;
  parser.Feed(stream);
  std::vector<bool> got;
  for (;;) {
    auto next = parser.Next();
    ASSERT_TRUE(next.ok());
    if (!next->has_value()) break;
    auto accepted = DecodeAccepted((*next)->payload);
    ASSERT_TRUE(accepted.ok());
    got.push_back(*accepted);
  }
  EXPECT_EQ(got, (std::vector<bool>{true, false, true}));
  EXPECT_EQ(parser.buffered(), 2u);
  parser.Feed(std::span<const std::uint8_t>(tail.data() + 2, tail.size() - 2));
  auto last = parser.Next();
  ASSERT_TRUE(last.ok() && last->has_value());
  EXPECT_EQ((*last)->type, PackageType::kPause);
}

TEST(RtdeProtocolTest, SizeSmallerThanTheHeaderIsAnError) {
  PackageParser parser;
  parser.Feed(Bytes({0x00, 0x02, 'U'}));
  auto next = parser.Next();
  ASSERT_FALSE(next.ok());
  EXPECT_EQ(next.error().field, "size");
}

TEST(RtdeProtocolTest, OutputSetupCarriesFrequencyAsBigEndianDoubleAndCommaNames) {
  const auto payload = EncodeOutputSetupRequest({500, {"timestamp", "actual_q"}});
  // 500.0 = 0x407F400000000000
  EXPECT_EQ(std::vector<std::uint8_t>(payload.begin(), payload.begin() + 8),
            Bytes({0x40, 0x7F, 0x40, 0, 0, 0, 0, 0}));
  EXPECT_EQ(std::string(payload.begin() + 8, payload.end()), "timestamp,actual_q");
  auto decoded = DecodeOutputSetupRequest(payload);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded->frequency_hz, 500);
  EXPECT_EQ(decoded->names, (std::vector<std::string>{"timestamp", "actual_q"}));
  EXPECT_FALSE(DecodeOutputSetupRequest(Bytes({0x40, 0x7F})).ok());
}

TEST(RtdeProtocolTest, SetupReplyAndTextMessageRoundTrip) {
  auto reply = DecodeSetupReply(EncodeSetupReply({1, {"DOUBLE", "NOT_FOUND"}}));
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply->recipe_id, 1);
  EXPECT_EQ(reply->types, (std::vector<std::string>{"DOUBLE", "NOT_FOUND"}));

  const auto text_payload = EncodeTextMessage({"hello", "RTDE", TextLevel::kWarning});
  EXPECT_EQ(text_payload.size(), 1u + 5 + 1 + 4 + 1);
  auto text = DecodeTextMessage(text_payload);
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text->message, "hello");
  EXPECT_EQ(text->source, "RTDE");
  EXPECT_EQ(text->level, TextLevel::kWarning);
  EXPECT_FALSE(DecodeTextMessage(Bytes({9, 'a'})).ok());
  EXPECT_FALSE(DecodeControllerVersion(Bytes({0, 0, 0, 5})).ok());
}

TEST(RtdeProtocolTest, SplitNamesKeepsEmptyFieldsButNotEmptyText) {
  EXPECT_TRUE(SplitNames("").empty());
  EXPECT_EQ(SplitNames("a,,b"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(JoinNames({"x", "y"}), "x,y");
}

}  // namespace
}  // namespace graspd::ur::rtde
