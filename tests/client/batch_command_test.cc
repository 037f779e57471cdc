// graspctl batch end to end against a real in-process graspd on the real
// clouds: the committed manifest writes every result, a rerun skips them, a
// deleted or truncated result is redone, two shards cover every scene once,
// and a missing file fails only its scene.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/graspctl/batch_manifest.h"
#include "client/graspctl/batch_results.h"
#include "core/io/cloud_file.h"
#include "tests/client/run_graspctl.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::RunWords;

// The ids after "<word> " at the start of each line of `text`.
std::set<std::string> IdsWith(const std::string& text, const std::string& word) {
  std::set<std::string> ids;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with(word + " ")) {
      const std::string rest = line.substr(word.size() + 1);
      ids.insert(rest.substr(0, rest.find(':')));
    }
  }
  return ids;
}

class BatchCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("graspctl_batch_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("GRASPD_DATA_DIR", graspd::testing::DataDir().c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("GRASPD_DATA_DIR");
    fs::remove_all(dir_);
  }

  int Batch(const std::string& manifest, const std::string& out,
            const std::vector<std::string>& extra, std::string* stdout_text,
            std::string* stderr_text) {
    std::vector<std::string> words = {"--server", server_.address(), "batch", "--manifest",
                                      manifest,   "--out",           out};
    words.insert(words.end(), extra.begin(), extra.end());
    return RunWords(words, stdout_text, stderr_text);
  }

  // The summary of a --json run.
  json BatchJson(const std::string& manifest, const std::string& out,
                 std::vector<std::string> extra, int expected_code) {
    extra.push_back("--json");
    std::string o, e;
    EXPECT_EQ(Batch(manifest, out, extra, &o, &e), expected_code) << e;
    return json::parse(o);
  }

  fs::path dir_;
  server::testing::TestServer server_;
};

const std::string kCommittedManifest = graspd::testing::SourcePath("deploy/batch/real_clouds.yaml");

TEST_F(BatchCommandTest, RealCloudsEveryResultThenRerunsSkipAndRedo) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  Result<std::vector<BatchScene>> scenes = LoadBatchManifest(kCommittedManifest, BatchDataDir());
  ASSERT_TRUE(scenes.ok()) << scenes.error().ToString();
  const std::string out = (dir_ / "results").string();
  const int n = static_cast<int>(scenes->size());

  std::string o, e;
  ASSERT_EQ(Batch(kCommittedManifest, out, {"--concurrency", "2"}, &o, &e), 0) << e;
  EXPECT_EQ(IdsWith(o, "done").size(), scenes->size()) << o;
  EXPECT_NE(o.find(std::to_string(n) + " done, 0 skipped, 0 failed"), std::string::npos) << o;
  int with_grasps = 0;
  for (const BatchScene& s : *scenes) {
    const std::string path = BatchResultPath(out, s.id);
    ASSERT_TRUE(BatchResultDone(path)) << path;
    const json result = json::parse(*ReadFileToString(path));
    EXPECT_GT(result["input_points"].get<int>(), 0) << s.id;
    EXPECT_EQ(result["request_id"], "batch-" + s.id);
    with_grasps += result["grasps"].empty() ? 0 : 1;
  }
  EXPECT_GE(with_grasps, n / 2);  // real tabletop scenes: most have grasps
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    ++files;
    EXPECT_FALSE(entry.path().filename().string().starts_with(".")) << entry.path();
  }
  EXPECT_EQ(files, scenes->size());  // results only: no temp or error files

  json rerun = BatchJson(kCommittedManifest, out, {}, 0);
  EXPECT_EQ(rerun["done"], 0);
  EXPECT_EQ(rerun["skipped"], n);
  EXPECT_EQ(rerun["failed"], 0);

  const std::string first = BatchResultPath(out, (*scenes)[0].id);
  const std::string second = BatchResultPath(out, (*scenes)[1].id);
  fs::remove(first);
  const std::string text = *ReadFileToString(second);
  std::ofstream(second, std::ios::trunc) << text.substr(0, text.size() / 2);  // a partial result
  std::string redo_out, redo_err;
  ASSERT_EQ(Batch(kCommittedManifest, out, {}, &redo_out, &redo_err), 0) << redo_err;
  EXPECT_EQ(IdsWith(redo_out, "done"), (std::set<std::string>{(*scenes)[0].id, (*scenes)[1].id}));
  EXPECT_EQ(IdsWith(redo_out, "skip").size(), scenes->size() - 2);
  EXPECT_TRUE(BatchResultDone(first));
  EXPECT_TRUE(BatchResultDone(second));
}

// One manifest entry in block style (a flow map "{...}" cannot hold "${...}").
std::string Scene(const std::string& id, const std::string& cloud) {
  return "  - id: " + id + "\n    cloud: " + cloud + "\n";
}

TEST_F(BatchCommandTest, TwoShardsCoverEverySceneOnce) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/krylon.pcd"));
  const fs::path manifest = dir_ / "shards.yaml";
  std::ofstream(manifest) << "scenes:\n"
                          << Scene("krylon", "${GRASPD_DATA_DIR}/clouds/gpd/krylon.pcd")
                          << Scene("milk", "${GRASPD_DATA_DIR}/clouds/pcl/milk.pcd")
                          << Scene("milk_color", "${GRASPD_DATA_DIR}/clouds/pcl/milk_color.pcd")
                          << Scene("mug", "${GRASPD_DATA_DIR}/clouds/gpd/table_mug.pcd")
                          << Scene("chef",
                                   "${GRASPD_DATA_DIR}/clouds/pcl/alignment_prerejective/chef.pcd");
  const std::string out = (dir_ / "results").string();
  std::string o0, e0, o1, e1;
  ASSERT_EQ(Batch(manifest.string(), out, {"--shard", "0/2"}, &o0, &e0), 0) << e0;
  ::setenv("GRASPD_BATCH_SHARD", "1", 1);
  ASSERT_EQ(Batch(manifest.string(), out,
                  {"--shard-index-env", "GRASPD_BATCH_SHARD", "--shards", "2"}, &o1, &e1),
            0)
      << e1;
  ::unsetenv("GRASPD_BATCH_SHARD");
  EXPECT_EQ(IdsWith(o0, "done"), (std::set<std::string>{"krylon", "milk_color", "chef"}));
  EXPECT_EQ(IdsWith(o1, "done"), (std::set<std::string>{"milk", "mug"}));
  EXPECT_TRUE(IdsWith(o0, "skip").empty());
  EXPECT_TRUE(IdsWith(o1, "skip").empty());
  for (const char* id : {"krylon", "milk", "milk_color", "mug", "chef"}) {
    EXPECT_TRUE(BatchResultDone(BatchResultPath(out, id))) << id;
  }
  json all = BatchJson(manifest.string(), out, {}, 0);
  EXPECT_EQ(all["skipped"], 5);
  EXPECT_EQ(all["done"], 0);
}

TEST_F(BatchCommandTest, MissingFileFailsOnlyItsScene) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/krylon.pcd"));
  const fs::path manifest = dir_ / "missing.yaml";
  std::ofstream(manifest) << "scenes:\n"
                          << Scene("krylon", "${GRASPD_DATA_DIR}/clouds/gpd/krylon.pcd")
                          << Scene("gone", "clouds/not_there.pcd")
                          << Scene("milk", "${GRASPD_DATA_DIR}/clouds/pcl/milk.pcd");
  const std::string out = (dir_ / "results").string();
  std::string o, e;
  EXPECT_EQ(Batch(manifest.string(), out, {"--concurrency", "3"}, &o, &e), 1);
  EXPECT_NE(e.find("error: scene gone: INVALID_ARGUMENT"), std::string::npos) << e;
  EXPECT_NE(e.find((dir_ / "clouds/not_there.pcd").string()), std::string::npos) << e;
  EXPECT_EQ(IdsWith(o, "done"), (std::set<std::string>{"krylon", "milk"}));
  EXPECT_NE(o.find("2 done, 0 skipped, 1 failed"), std::string::npos) << o;
  EXPECT_FALSE(fs::exists(BatchResultPath(out, "gone")));
  auto error_text = ReadFileToString(BatchErrorPath(out, "gone"));
  ASSERT_TRUE(error_text.ok()) << "no error record for the missing scene";
  const json error = json::parse(*error_text);
  EXPECT_EQ(error["id"], "gone");
  EXPECT_EQ(error["code"], "INVALID_ARGUMENT");

  // The error record is not a result: the rerun tries again and still fails.
  json rerun = BatchJson(manifest.string(), out, {}, 1);
  EXPECT_EQ(rerun["skipped"], 2);
  EXPECT_EQ(rerun["failed"], 1);
  ASSERT_EQ(rerun["failures"].size(), 1u);
  EXPECT_EQ(rerun["failures"][0]["id"], "gone");

  // A bad manifest stops before any call: exit 2 naming the key.
  std::ofstream(dir_ / "bad.yaml") << "scenes: [{id: x, clouds: a.pcd}]\n";
  EXPECT_EQ(Batch((dir_ / "bad.yaml").string(), out, {}, &o, &e), 2);
  EXPECT_NE(e.find("scenes[0].clouds"), std::string::npos) << e;
}

// No data folder in the environment: a manifest that uses ${GRASPD_DATA_DIR}
// stops before any call (exit 2, naming the key and --data-dir) instead of
// reading some ../shared/data of the working directory; --data-dir runs it.
TEST_F(BatchCommandTest, DataDirComesFromTheFlagOrTheEnvironmentOnly) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/krylon.pcd"));
  const std::string data = graspd::testing::DataDir().string();
  const char* grasp_env = std::getenv("GRASP_DATA_DIR");
  const std::optional<std::string> saved_grasp =
      grasp_env ? std::optional<std::string>(grasp_env) : std::nullopt;
  ::unsetenv("GRASPD_DATA_DIR");
  ::unsetenv("GRASP_DATA_DIR");
  const fs::path manifest = dir_ / "data_dir.yaml";
  std::ofstream(manifest) << "scenes:\n"
                          << Scene("krylon", "${GRASPD_DATA_DIR}/clouds/gpd/krylon.pcd");
  const std::string out = (dir_ / "results").string();
  std::string o, e;
  const int no_folder = Batch(manifest.string(), out, {}, &o, &e);
  const std::string no_folder_err = e;
  const int with_flag = Batch(manifest.string(), out, {"--data-dir", data}, &o, &e);
  const std::string with_flag_out = o;
  const std::string with_flag_err = e;
  if (saved_grasp) ::setenv("GRASP_DATA_DIR", saved_grasp->c_str(), 1);

  EXPECT_EQ(no_folder, 2) << no_folder_err;
  EXPECT_NE(no_folder_err.find("scenes[0].cloud"), std::string::npos) << no_folder_err;
  EXPECT_NE(no_folder_err.find("--data-dir"), std::string::npos) << no_folder_err;
  EXPECT_EQ(no_folder_err.find("shared/data"), std::string::npos) << no_folder_err;
  EXPECT_FALSE(fs::exists(BatchErrorPath(out, "krylon")));  // nothing was sent
  EXPECT_EQ(with_flag, 0) << with_flag_err;
  EXPECT_EQ(IdsWith(with_flag_out, "done"), (std::set<std::string>{"krylon"})) << with_flag_out;
  EXPECT_TRUE(BatchResultDone(BatchResultPath(out, "krylon")));

  // The flag wins over the environment.
  ::setenv("GRASPD_DATA_DIR", (dir_ / "elsewhere").c_str(), 1);
  fs::remove_all(out);
  EXPECT_EQ(Batch(manifest.string(), out, {"--data-dir", data}, &o, &e), 0) << e;
  EXPECT_TRUE(BatchResultDone(BatchResultPath(out, "krylon")));
}

}  // namespace
}  // namespace graspd::graspctl
