// The batch manifest: paths, defaults, every scene check, and the committed
// example over the real clouds.
#include "client/graspctl/batch_manifest.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "tests/support/test_data.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;

Result<std::vector<BatchScene>> Parse(const std::string& text) {
  return ParseBatchManifest(text, "/m", "/data");
}

std::string FieldOf(const std::string& text) {
  Result<std::vector<BatchScene>> r = Parse(text);
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? "" : r.error().field;
}

TEST(BatchManifestTest, ResolvesPathsAndAppliesDefaults) {
  Result<std::vector<BatchScene>> r = Parse(R"(
defaults: {planner: antipodal, max_grasps: 5, gripper: [0.08, 0.03]}
scenes:
  - {id: a, cloud: "${GRASPD_DATA_DIR}/clouds/x.pcd"}
  - {id: b.2, cloud: "${GRASP_DATA_DIR}/y.ply", planner: box, max_grasps: 2, gripper: "0.1"}
  - {id: c_3, cloud: rel/z.pcd}
  - {id: d-4, cloud: /abs/w.pcd}
  - id: e
    depth: d.png
    color: c.png
    intrinsics: cam.json
    depth_scale: 0.0002
    target: bottle
    planner: auto
)");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->size(), 5u);
  const auto& s = *r;
  EXPECT_EQ(s[0].id, "a");
  EXPECT_EQ(s[0].plan.scene.cloud_path, "/data/clouds/x.pcd");
  EXPECT_EQ(s[0].plan.planner, "antipodal");
  EXPECT_EQ(s[0].plan.max_grasps, 5u);
  EXPECT_EQ(s[0].plan.gripper, (std::vector<double>{0.08, 0.03}));
  EXPECT_EQ(s[1].plan.scene.cloud_path, "/data/y.ply");
  EXPECT_EQ(s[1].plan.planner, "box");
  EXPECT_EQ(s[1].plan.max_grasps, 2u);
  EXPECT_EQ(s[1].plan.gripper, (std::vector<double>{0.1}));
  EXPECT_EQ(s[2].plan.scene.cloud_path, "/m/rel/z.pcd");
  EXPECT_EQ(s[3].plan.scene.cloud_path, "/abs/w.pcd");
  EXPECT_EQ(s[4].plan.scene.depth_path, "/m/d.png");
  EXPECT_EQ(s[4].plan.scene.color_path, "/m/c.png");
  EXPECT_EQ(s[4].plan.scene.intrinsics_path, "/m/cam.json");
  EXPECT_DOUBLE_EQ(s[4].plan.scene.depth_scale_m, 0.0002);
  EXPECT_EQ(s[4].plan.target, "bottle");
  EXPECT_EQ(s[4].plan.planner, "auto");
}

TEST(BatchManifestTest, ErrorsNameTheKey) {
  EXPECT_EQ(FieldOf("scenes: [{id: a, clouds: x.pcd}]"), "scenes[0].clouds");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd}, {id: a, cloud: y.pcd}]"), "scenes[1].id");
  EXPECT_EQ(FieldOf("scenes: [{id: a/b, cloud: x.pcd}]"), "scenes[0].id");
  EXPECT_EQ(FieldOf("scenes: [{id: .a, cloud: x.pcd}]"), "scenes[0].id");
  EXPECT_EQ(FieldOf("scenes: [{id: a.error, cloud: x.pcd}]"), "scenes[0].id");
  EXPECT_EQ(FieldOf("scenes: [{cloud: x.pcd}]"), "scenes[0].id");
  EXPECT_EQ(FieldOf("scenes: [{id: a}]"), "scenes[0]");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, depth: d.png, intrinsics: c.json}]"),
            "scenes[0]");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.txt}]"), "scenes[0].cloud");
  EXPECT_EQ(FieldOf("scenes: [{id: a, depth: d.png}]"), "scenes[0].intrinsics");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, target: bottle}]"), "scenes[0].target");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, planner: generative}]"), "scenes[0].planner");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, planner: best}]"), "scenes[0].planner");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, max_grasps: many}]"), "scenes[0].max_grasps");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, max_grasps: -1}]"), "scenes[0].max_grasps");
  EXPECT_EQ(FieldOf("scenes: [{id: a, cloud: x.pcd, gripper: [0.1, x]}]"), "scenes[0].gripper");
  EXPECT_EQ(FieldOf("defaults: {planner: box, id: a}\nscenes: [{id: a, cloud: x.pcd}]"),
            "defaults.id");
  EXPECT_EQ(FieldOf("scene: []"), "scene");
  EXPECT_EQ(FieldOf("scenes: []"), "scenes");
  EXPECT_EQ(FieldOf("[1, 2]"), "manifest");
  EXPECT_EQ(FieldOf("scenes: [unclosed"), "manifest");
}

TEST(BatchManifestTest, LoadNamesTheFileAndResolvesAgainstItsFolder) {
  const fs::path dir = fs::path(::testing::TempDir()) / "batch_manifest_load";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "m.yaml") << "scenes: [{id: a, cloud: clouds/a.pcd}]\n";
    std::ofstream(dir / "bad.yaml") << "scenes: [{id: a, cloud: a.pcd, color: c.png}]\n";
  }
  Result<std::vector<BatchScene>> ok = LoadBatchManifest((dir / "m.yaml").string(), std::nullopt);
  ASSERT_TRUE(ok.ok()) << ok.error().ToString();
  EXPECT_EQ((*ok)[0].plan.scene.cloud_path, (dir / "clouds/a.pcd").string());
  Result<std::vector<BatchScene>> bad =
      LoadBatchManifest((dir / "bad.yaml").string(), std::nullopt);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, (dir / "bad.yaml").string() + ": scenes[0]");
  EXPECT_FALSE(LoadBatchManifest((dir / "missing.yaml").string(), std::nullopt).ok());
  fs::remove_all(dir);
}

// deploy/batch/real_clouds.yaml parses and every file it names is in the data folder.
TEST(BatchManifestTest, CommittedExampleNamesRealFiles) {
  const fs::path data = graspd::testing::DataDir();
  GRASPD_REQUIRE_DATA(data / "clouds");
  Result<std::string> text =
      ReadFileToString(graspd::testing::SourcePath("deploy/batch/real_clouds.yaml"));
  ASSERT_TRUE(text.ok());
  Result<std::vector<BatchScene>> scenes = ParseBatchManifest(*text, "/unused", data.string());
  ASSERT_TRUE(scenes.ok()) << scenes.error().ToString();
  EXPECT_GE(scenes->size(), 8u);
  for (const BatchScene& s : *scenes) {
    for (const std::string& path : {s.plan.scene.cloud_path, s.plan.scene.depth_path,
                                    s.plan.scene.color_path, s.plan.scene.intrinsics_path}) {
      if (!path.empty()) {
        EXPECT_TRUE(fs::exists(path)) << s.id << ": " << path;
      }
    }
  }
}

// Sets (or, for nullptr, unsets) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) saved_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (saved_) {
      ::setenv(name_, saved_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> saved_;
};

// The data folder comes from the environment or nowhere: no development-layout
// fallback such as ../shared/data.
TEST(BatchManifestTest, DataDirFromEnvironmentOnly) {
  ScopedEnv graspd_dir("GRASPD_DATA_DIR", "/x");
  ScopedEnv grasp_dir("GRASP_DATA_DIR", "/y");
  EXPECT_EQ(BatchDataDir(), std::optional<std::string>("/x"));
  ::unsetenv("GRASPD_DATA_DIR");
  EXPECT_EQ(BatchDataDir(), std::optional<std::string>("/y"));
  ::setenv("GRASP_DATA_DIR", "", 1);
  EXPECT_EQ(BatchDataDir(), std::nullopt);
  ::unsetenv("GRASP_DATA_DIR");
  EXPECT_EQ(BatchDataDir(), std::nullopt);
}

// Without a data folder a ${GRASPD_DATA_DIR} path is an error naming its key
// (not a guess relative to the working directory); the manifest's own relative
// and absolute paths need no data folder.
TEST(BatchManifestTest, DataDirPathWithoutADataFolderNamesTheKey) {
  const std::string manifest = R"(
scenes:
  - id: rel
    cloud: clouds/a.pcd
  - id: abs
    cloud: /abs/b.ply
  - id: data
    depth: d.png
    intrinsics: ${GRASPD_DATA_DIR}/cam.json
)";
  Result<std::vector<BatchScene>> none = ParseBatchManifest(manifest, "/m", std::nullopt);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().field, "scenes[2].intrinsics");
  EXPECT_EQ(none.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(none.error().message.find("--data-dir"), std::string::npos) << none.error().message;
  EXPECT_NE(none.error().message.find("GRASPD_DATA_DIR"), std::string::npos);
  Result<std::vector<BatchScene>> legacy = ParseBatchManifest(
      "scenes:\n  - id: a\n    cloud: ${GRASP_DATA_DIR}/x.pcd\n", "/m", std::nullopt);
  ASSERT_FALSE(legacy.ok());
  EXPECT_EQ(legacy.error().field, "scenes[0].cloud");

  Result<std::vector<BatchScene>> given = ParseBatchManifest(manifest, "/m", "/given/data");
  ASSERT_TRUE(given.ok()) << given.error().ToString();
  EXPECT_EQ((*given)[0].plan.scene.cloud_path, "/m/clouds/a.pcd");
  EXPECT_EQ((*given)[1].plan.scene.cloud_path, "/abs/b.ply");
  EXPECT_EQ((*given)[2].plan.scene.depth_path, "/m/d.png");
  EXPECT_EQ((*given)[2].plan.scene.intrinsics_path, "/given/data/cam.json");
  for (const BatchScene& s : *given) {
    for (const std::string& path :
         {s.plan.scene.cloud_path, s.plan.scene.depth_path, s.plan.scene.intrinsics_path}) {
      EXPECT_EQ(path.find("shared/data"), std::string::npos) << path;
    }
  }
}

// LoadBatchManifest with no data folder: relative paths are the manifest's
// folder's, whatever the working directory; a ${GRASPD_DATA_DIR} path names
// the file and the key.
TEST(BatchManifestTest, LoadWithoutADataFolderUsesOnlyTheManifestsFolder) {
  const fs::path dir = fs::path(::testing::TempDir()) / "batch_manifest_no_data_dir";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub/m.yaml") << "scenes:\n  - id: a\n    cloud: ../clouds/a.pcd\n";
  std::ofstream(dir / "sub/data.yaml")
      << "scenes:\n  - id: a\n    cloud: ${GRASPD_DATA_DIR}/clouds/a.pcd\n";
  Result<std::vector<BatchScene>> ok =
      LoadBatchManifest((dir / "sub/m.yaml").string(), std::nullopt);
  ASSERT_TRUE(ok.ok()) << ok.error().ToString();
  EXPECT_EQ((*ok)[0].plan.scene.cloud_path, (dir / "sub/../clouds/a.pcd").string());
  Result<std::vector<BatchScene>> data =
      LoadBatchManifest((dir / "sub/data.yaml").string(), std::nullopt);
  ASSERT_FALSE(data.ok());
  EXPECT_EQ(data.error().field, (dir / "sub/data.yaml").string() + ": scenes[0].cloud");
  Result<std::vector<BatchScene>> given = LoadBatchManifest((dir / "sub/data.yaml").string(), "/d");
  ASSERT_TRUE(given.ok()) << given.error().ToString();
  EXPECT_EQ((*given)[0].plan.scene.cloud_path, "/d/clouds/a.pcd");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace graspd::graspctl
