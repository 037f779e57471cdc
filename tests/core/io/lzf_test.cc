#include "core/io/lzf.h"

#include <random>
#include <string>

#include <gtest/gtest.h>

namespace graspd::io_internal {
namespace {

std::string RoundTrip(const std::string& in) {
  const std::string packed = LzfCompress(in);
  std::string out(in.size(), '\0');
  const std::string why = LzfDecompress(packed, out.data(), out.size());
  EXPECT_EQ(why, "");
  return out;
}

TEST(LzfTest, RoundTripsAssortedInputs) {
  std::mt19937 rng(7);
  std::string random(100'000, '\0');
  for (char& c : random) c = static_cast<char>(rng());
  std::string repetitive;
  for (int i = 0; i < 20'000; ++i) repetitive += "xyz" + std::to_string(i % 17);
  const std::string inputs[] = {"",
                                "a",
                                "ab",
                                "abc",
                                std::string(31, 'q'),
                                std::string(32, 'q'),
                                std::string(33, 'q'),
                                std::string(100'000, '\0'),
                                random,
                                repetitive};
  for (const std::string& in : inputs) EXPECT_EQ(RoundTrip(in), in) << in.size();
}

TEST(LzfTest, RoundTripsShortPeriodsThroughOverlappingReferences) {
  std::mt19937 rng(5);
  for (std::size_t period = 1; period <= 40; ++period) {
    std::string in;
    for (std::size_t i = 0; i < 3000; ++i) in.push_back(static_cast<char>('a' + i % period));
    for (int i = 0; i < 50; ++i) in.push_back(static_cast<char>(rng()));
    EXPECT_EQ(RoundTrip(in), in) << "period " << period;
  }
}

TEST(LzfTest, CompressesRepetitiveDataAndBoundsIncompressibleGrowth) {
  // Runs of at most 264 bytes, 3 bytes each.
  EXPECT_LT(LzfCompress(std::string(100'000, '\0')).size(), 1200u);
  std::mt19937 rng(3);
  std::string random(64'000, '\0');
  for (char& c : random) c = static_cast<char>(rng());
  EXPECT_LE(LzfCompress(random).size(), random.size() + random.size() / 32 + 1);
}

TEST(LzfTest, DecodesHandWrittenStreamWithOverlappingReference) {
  // Literal "abc", then a reference 3 back of length 6 (ctrl (6-2)<<5, distance-1 = 2).
  const std::string stream = std::string(
                                 "\x02"
                                 "abc",
                                 4) +
                             std::string("\x80\x02", 2);
  std::string out(9, '\0');
  EXPECT_EQ(LzfDecompress(stream, out.data(), out.size()), "");
  EXPECT_EQ(out, "abcabcabc");
}

TEST(LzfTest, RejectsCorruptStreams) {
  std::string out(16, '\0');
  // Reference before the start of the output.
  EXPECT_NE(LzfDecompress(std::string("\x20\x05", 2), out.data(), 3), "");
  // Literal run longer than the input.
  EXPECT_NE(LzfDecompress(std::string("\x05"
                                      "ab",
                                      3),
                          out.data(), 6),
            "");
  // Literal run longer than the output.
  EXPECT_NE(LzfDecompress(std::string("\x03"
                                      "abcd",
                                      5),
                          out.data(), 2),
            "");
  // Truncated long reference.
  EXPECT_NE(LzfDecompress(std::string("\x00"
                                      "a"
                                      "\xe0",
                                      3),
                          out.data(), 16),
            "");
  // Back reference running past the output.
  EXPECT_NE(LzfDecompress(std::string("\x00"
                                      "a"
                                      "\xc0\x00",
                                      4),
                          out.data(), 4),
            "");
  // Too little output.
  const std::string why = LzfDecompress(std::string("\x00"
                                                    "a",
                                                    2),
                                        out.data(), 2);
  EXPECT_NE(why.find("expected 2"), std::string::npos) << why;
}

}  // namespace
}  // namespace graspd::io_internal
