// Class-name files, darknet [net] sizes and .weights headers on small
// hand-written files and on the shared Yolo-Fastest files.
#include "core/detection/model_files.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/test_data.h"

namespace graspd::detection_internal {
namespace {

using ::graspd::testing::DataPath;

std::string WriteTemp(const std::string& name, const std::string& bytes) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("graspd_model_files_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

TEST(ModelFilesTest, ClassNamesDropCarriageReturnsAndTrailingBlankLines) {
  const auto path = WriteTemp("crlf.names", "person\r\nbicycle\r\ntraffic light\r\n\r\n\n");
  const auto names = ReadClassNames(path, "names");
  ASSERT_TRUE(names.ok()) << names.error().ToString();
  ASSERT_EQ(names->size(), 3u);
  EXPECT_EQ((*names)[2], "traffic light");
  std::filesystem::remove(path);
}

TEST(ModelFilesTest, ClassNamesErrorsNameTheField) {
  const auto missing = ReadClassNames("/nonexistent.names", "detector.names_path");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(missing.error().field, "detector.names_path");
  const auto gap = WriteTemp("gap.names", "a\n\nb\n");
  EXPECT_FALSE(ReadClassNames(gap, "f").ok());
  std::filesystem::remove(gap);
}

TEST(ModelFilesTest, CocoNamesHoldEightyClasses) {
  const auto path = DataPath("detector/yolo-fastest-1.1/coco.names");
  GRASPD_REQUIRE_DATA(path);
  const auto names = ReadClassNames(path.string(), "f");
  ASSERT_TRUE(names.ok());
  EXPECT_EQ(names->size(), 80u);
  EXPECT_EQ(names->back(), "toothbrush");
}

TEST(ModelFilesTest, DarknetInputSizeComesFromTheNetSectionOnly) {
  const auto path = WriteTemp("a.cfg",
                              "# comment\n[net]\nbatch=1\nwidth = 416 # input\nheight=288\n"
                              "[convolutional]\nwidth=7\n");
  const auto size = ReadDarknetInputSize(path, "cfg");
  ASSERT_TRUE(size.ok()) << size.error().ToString();
  EXPECT_EQ(size->width_px, 416);
  EXPECT_EQ(size->height_px, 288);
  std::filesystem::remove(path);

  const auto bad = WriteTemp("b.cfg", "[net]\nwidth=abc\nheight=320\n");
  const auto error = ReadDarknetInputSize(bad, "detector.config_path");
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.error().field, "detector.config_path");
  std::filesystem::remove(bad);
}

TEST(ModelFilesTest, YoloFastestCfgIs320Square) {
  const auto path = DataPath("detector/yolo-fastest-1.1/yolo-fastest-1.1-xl.cfg");
  GRASPD_REQUIRE_DATA(path);
  const auto size = ReadDarknetInputSize(path.string(), "cfg");
  ASSERT_TRUE(size.ok());
  EXPECT_EQ(size->width_px, 320);
  EXPECT_EQ(size->height_px, 320);
}

TEST(ModelFilesTest, WeightsPayloadExcludesTheHeader) {
  // Format 0.2: 12 bytes of version, 8 of `seen`.
  std::string v02(20, '\0');
  v02[4] = 2;
  v02 += std::string(40, 'x');
  const auto wide = WriteTemp("v02.weights", v02);
  EXPECT_EQ(ReadDarknetPayloadBytes(wide, "w").value(), 40u);
  // Format 0.1: `seen` is 4 bytes.
  std::string v01(16, '\0');
  v01[4] = 1;
  v01 += std::string(8, 'x');
  const auto narrow = WriteTemp("v01.weights", v01);
  EXPECT_EQ(ReadDarknetPayloadBytes(narrow, "w").value(), 8u);
  const auto tiny = WriteTemp("tiny.weights", "abc");
  EXPECT_FALSE(ReadDarknetPayloadBytes(tiny, "w").ok());
  for (const auto& p : {wide, narrow, tiny}) std::filesystem::remove(p);
}

}  // namespace
}  // namespace graspd::detection_internal
