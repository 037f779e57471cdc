// ClassMethodTable: the compiled-in COCO table, YAML parsing and overrides.
#include "core/object_segmentation/class_method_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// The detector's class names file is the authority on spelling.
TEST(ClassMethodTable, BuiltInMapsEveryCocoClassOfTheDetectorExactlyOnce) {
  const auto path = testing::DataPath("detector/yolo-fastest-1.1/coco.names");
  GRASPD_REQUIRE_DATA(path);
  const std::vector<std::string> names = ReadLines(path);
  ASSERT_EQ(names.size(), 80u);
  const ClassMethodTable& table = ClassMethodTable::BuiltIn();
  EXPECT_EQ(table.entries().size(), 80u) << "one entry per class, nothing else";
  for (const std::string& name : names) EXPECT_TRUE(table.Contains(name)) << name;
}

TEST(ClassMethodTable, BuiltInIsTheRepositoryYaml) {
  const std::string path = graspd::testing::SourcePath("config/coco_segmentation_methods.yaml");
  const Result<ClassMethodTable> file = ClassMethodTable::LoadFile(path);
  ASSERT_TRUE(file.ok()) << file.error().ToString();
  EXPECT_EQ(file->entries(), ClassMethodTable::BuiltIn().entries());
  EXPECT_EQ(file->default_method(), ClassMethodTable::BuiltIn().default_method());
}

TEST(ClassMethodTable, BuiltInFollowsThePaper) {
  const ClassMethodTable& table = ClassMethodTable::BuiltIn();
  for (const char* name : {"bottle", "cup", "wine glass", "vase"}) {
    EXPECT_EQ(table.MethodFor(name), SegmentationMethod::kCylinder) << name;
  }
  for (const char* name : {"laptop", "refrigerator", "tvmonitor", "oven", "microwave"}) {
    EXPECT_EQ(table.MethodFor(name), SegmentationMethod::kVerticalPlanarWithHandle) << name;
  }
  for (const char* name : {"sports ball", "orange", "apple"}) {
    EXPECT_EQ(table.MethodFor(name), SegmentationMethod::kSphere) << name;
  }
  for (const char* name : {"dog", "cat", "horse", "backpack", "person", "teddy bear"}) {
    EXPECT_EQ(table.MethodFor(name), SegmentationMethod::kRegionGrowing) << name;
  }
  EXPECT_EQ(table.MethodFor("diningtable"), SegmentationMethod::kHorizontalPlanar);
  EXPECT_EQ(table.MethodFor("keyboard"), SegmentationMethod::kHorizontalPlanar);
  EXPECT_EQ(table.MethodFor("book"), SegmentationMethod::kPlanar);
  EXPECT_EQ(table.MethodFor("mouse"), SegmentationMethod::kTabletop);
}

TEST(ClassMethodTable, UnknownClassGetsTheDefault) {
  const ClassMethodTable& table = ClassMethodTable::BuiltIn();
  EXPECT_FALSE(table.Contains("flux capacitor"));
  EXPECT_EQ(table.MethodFor("flux capacitor"), table.default_method());
  EXPECT_EQ(table.default_method(), SegmentationMethod::kRegionGrowing);
  EXPECT_FALSE(table.Contains("Bottle")) << "names are case-sensitive, as the detector's";
}

TEST(ClassMethodTable, OverridesApplyOnACopy) {
  const ClassMethodTable& table = ClassMethodTable::BuiltIn();
  const ClassMethodTable custom =
      table.With({{"bottle", SegmentationMethod::kNone}, {"drill", SegmentationMethod::kTabletop}});
  EXPECT_EQ(custom.MethodFor("bottle"), SegmentationMethod::kNone);
  EXPECT_EQ(custom.MethodFor("drill"), SegmentationMethod::kTabletop);
  EXPECT_EQ(custom.MethodFor("cup"), SegmentationMethod::kCylinder);
  EXPECT_EQ(custom.entries().size(), 81u);
  EXPECT_EQ(table.MethodFor("bottle"), SegmentationMethod::kCylinder) << "the original is intact";
}

TEST(ClassMethodTable, ParsesACustomTable) {
  const auto table = ClassMethodTable::Parse(
      "default: none\nclasses:\n  drill: tabletop\n  \"power strip\": planar\n", "cell.yaml");
  ASSERT_TRUE(table.ok()) << table.error().ToString();
  EXPECT_EQ(table->default_method(), SegmentationMethod::kNone);
  EXPECT_EQ(table->MethodFor("drill"), SegmentationMethod::kTabletop);
  EXPECT_EQ(table->MethodFor("power strip"), SegmentationMethod::kPlanar);
  EXPECT_EQ(table->MethodFor("bottle"), SegmentationMethod::kNone);

  const auto no_default = ClassMethodTable::Parse("classes: {}\n", "empty.yaml");
  ASSERT_TRUE(no_default.ok()) << no_default.error().ToString();
  EXPECT_EQ(no_default->default_method(), SegmentationMethod::kRegionGrowing);
}

void ExpectError(std::string_view yaml, const std::string& needle) {
  const auto table = ClassMethodTable::Parse(yaml, "bad.yaml");
  ASSERT_FALSE(table.ok()) << yaml;
  EXPECT_EQ(table.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(table.error().field, "bad.yaml");
  EXPECT_NE(table.error().message.find(needle), std::string::npos)
      << "expected \"" << needle << "\" in: " << table.error().message;
}

TEST(ClassMethodTable, MalformedTablesAreInvalidArgumentNamingSourceAndKey) {
  ExpectError("classes:\n  dog: cylindre\n", "line 2: classes.dog: unknown segmentation method");
  ExpectError("classes:\n  dog: cylindre\n", "\"cylindre\"");
  ExpectError("default: fancy\nclasses: {}\n", "default: unknown segmentation method");
  ExpectError("classes: [dog, cat\n", "line");
  ExpectError("default: none\n", "missing the `classes` map");
  ExpectError("classes: [dog, cat]\n", "classes: expected a map");
  ExpectError("classes:\n  dog: [cylinder]\n", "classes.dog: expected a method name");
  ExpectError("clases:\n  dog: sphere\n", "unknown key \"clases\"");
  ExpectError("classes:\n  dog: sphere\n  dog: cylinder\n", "classes.dog: listed twice");
  ExpectError("", "expected a map");
  ExpectError("- just\n- a list\n", "expected a map");
}

TEST(ClassMethodTable, LoadFileOfAMissingPathNamesIt) {
  const auto table = ClassMethodTable::LoadFile("/nonexistent/methods.yaml");
  ASSERT_FALSE(table.ok());
  EXPECT_EQ(table.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(table.error().field, "/nonexistent/methods.yaml");
}

}  // namespace
}  // namespace graspd
