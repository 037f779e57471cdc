#include "client/graspctl/commands/batch_command.h"

#include <CLI/CLI.hpp>

#include <atomic>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "client/graspctl/batch_manifest.h"
#include "client/graspctl/batch_results.h"
#include "client/graspctl/batch_shard.h"
#include "client/graspctl/commands.h"
#include "client/graspctl/plan_request.h"
#include "client/graspctl/response_json.h"
#include "client/graspd_client.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool ParseInt(const std::string& text, int* out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

// Parses --shard ("I/N", may be empty) into args and checks the shard options together.
std::string FinishBatchArgs(BatchArgs& args, const std::string& shard_text) {
  if (!shard_text.empty()) {
    if (!args.shard_index_env.empty()) {
      return UsageError("--shard: give either --shard I/N or --shard-index-env VAR --shards N");
    }
    const std::size_t slash = shard_text.find('/');
    if (slash == std::string::npos || !ParseInt(shard_text.substr(0, slash), &args.shard_index) ||
        !ParseInt(shard_text.substr(slash + 1), &args.shard_count)) {
      return UsageError("--shard: expected I/N with whole numbers, got '" + shard_text + "'");
    }
    if (args.shard_count < 1) return UsageError("--shard: N must be at least 1");
    if (args.shard_index < 0 || args.shard_index >= args.shard_count) {
      return UsageError("--shard: I must be in [0, N), got '" + shard_text + "'");
    }
  } else if (args.shard_index_env.empty() && args.shard_count != 1) {
    return UsageError("--shards: needs --shard-index-env (or use --shard I/N)");
  }
  return "";
}

enum class SceneState { kDone, kSkipped, kFailed };

struct SceneOutcome {
  SceneState state = SceneState::kFailed;
  std::string error;  // "<CODE>: <message>" when failed
  double seconds = 0;
  int objects = 0;
  int grasps = 0;
};

// Records the failure beside the results (never counted as done).
SceneOutcome Fail(const std::string& dir, const std::string& id, std::string code,
                  const std::string& message) {
  SceneOutcome outcome;
  outcome.error = code + ": " + message;
  const json record = {{"id", id}, {"code", code}, {"error", message}};
  if (MaybeError e = WriteFileAtomically(BatchErrorPath(dir, id), record.dump(2) + "\n")) {
    outcome.error += " (and " + e->ToString() + ")";
  }
  return outcome;
}

SceneOutcome RunScene(client::GraspdClient& client, const BatchScene& scene,
                      const BatchArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::string result_path = BatchResultPath(args.out_dir, scene.id);
  if (BatchResultDone(result_path)) {
    SceneOutcome skipped;
    skipped.state = SceneState::kSkipped;
    return skipped;
  }
  Result<LoadedPlan> loaded = LoadPlan(scene.plan, false);
  if (!loaded.ok()) {
    return Fail(args.out_dir, scene.id, ErrorCodeName(loaded.error().code),
                loaded.error().ToString());
  }
  client::CallOptions call;
  call.deadline = std::chrono::milliseconds(args.deadline_ms);
  call.request_id = "batch-" + scene.id;
  graspd::v1::PlanGraspsResponse response;
  const grpc::Status status = client.PlanGrasps(loaded->request, &response, call);
  if (!status.ok()) {
    return Fail(args.out_dir, scene.id, std::string(client::StatusCodeName(status.error_code())),
                status.error_message());
  }
  if (MaybeError e = WriteFileAtomically(result_path, ResponseToJson(response) + "\n")) {
    return Fail(args.out_dir, scene.id, ErrorCodeName(e->code), e->ToString());
  }
  std::error_code ignored;  // a stale error record from an earlier run
  fs::remove(BatchErrorPath(args.out_dir, scene.id), ignored);
  SceneOutcome outcome;
  outcome.state = SceneState::kDone;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.objects = response.objects_size();
  outcome.grasps = response.grasps_size();
  return outcome;
}

void PrintSceneLine(const std::string& id, const SceneOutcome& o, bool json_mode, std::ostream& out,
                    std::ostream& err) {
  if (o.state == SceneState::kFailed) {
    err << "error: scene " << id << ": " << o.error << "\n";
  } else if (!json_mode) {
    if (o.state == SceneState::kSkipped) {
      out << "skip " << id << ": result exists\n";
    } else {
      out << "done " << id << ": " << o.objects << " object(s), " << o.grasps << " grasp(s), "
          << static_cast<int>(o.seconds * 1000) << " ms\n";
    }
  }
}

}  // namespace

AddedCommand AddBatchCommand(CLI::App& app, GraspctlArgs& args) {
  BatchArgs& batch = args.batch;
  auto shard_text = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "plan every scene of a manifest, one DIR/<id>.json each; reruns skip done scenes");
  cmd->add_option("--manifest", batch.manifest_path, "YAML list of scenes (docs/batch.md)")
      ->required();
  cmd->add_option("--out", batch.out_dir, "folder for the results (created when missing)")
      ->required();
  cmd->add_option("--data-dir", batch.data_dir,
                  "folder a manifest's ${GRASPD_DATA_DIR} stands for (default: $GRASPD_DATA_DIR, "
                  "else $GRASP_DATA_DIR; no built-in default)");
  cmd->add_option("--shard", *shard_text, "I/N: only scenes whose index % N == I");
  cmd->add_option("--shard-index-env", batch.shard_index_env,
                  "read the shard index I from this environment variable (e.g. "
                  "JOB_COMPLETION_INDEX); needs --shards");
  cmd->add_option("--shards", batch.shard_count, "N, with --shard-index-env")
      ->check(CLI::Range(1, 1'000'000));
  cmd->add_option("--concurrency", batch.concurrency, "PlanGrasps calls at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--deadline-ms", batch.deadline_ms, "per scene")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", batch.json, "print the summary as JSON");
  return {cmd, [&batch, shard_text] { return FinishBatchArgs(batch, *shard_text); }};
}

int RunBatch(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  const BatchArgs& batch = args.batch;
  Result<BatchShard> shard = ResolveBatchShard(batch);
  if (!shard.ok()) return ReportLocalError(shard.error(), err);
  const std::optional<std::string> data_dir =
      batch.data_dir.empty() ? BatchDataDir() : std::optional<std::string>(batch.data_dir);
  Result<std::vector<BatchScene>> scenes = LoadBatchManifest(batch.manifest_path, data_dir);
  if (!scenes.ok()) return ReportLocalError(scenes.error(), err);
  std::error_code ec;
  fs::create_directories(batch.out_dir, ec);
  if (ec || !fs::is_directory(batch.out_dir)) {
    return ReportLocalError(InvalidArgument("--out " + batch.out_dir, "cannot create the folder"),
                            err);
  }
  const std::vector<std::size_t> mine = ShardSceneIndices(scenes->size(), *shard);

  client::GraspdClient client(ClientOptionsFor(args));
  std::vector<SceneOutcome> outcomes(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  const auto start = std::chrono::steady_clock::now();
  auto work = [&] {
    for (std::size_t k = next.fetch_add(1); k < mine.size(); k = next.fetch_add(1)) {
      const BatchScene& scene = (*scenes)[mine[k]];
      outcomes[k] = RunScene(client, scene, batch);
      std::lock_guard<std::mutex> lock(print_mutex);
      PrintSceneLine(scene.id, outcomes[k], batch.json, out, err);
    }
  };
  std::vector<std::thread> workers;
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(batch.concurrency),
                                                    std::max<std::size_t>(mine.size(), 1));
  for (std::size_t i = 0; i < threads; ++i) workers.emplace_back(work);
  for (std::thread& t : workers) t.join();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int done = 0, skipped = 0, failed = 0;
  json failures = json::array();
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const SceneOutcome& o = outcomes[k];
    done += o.state == SceneState::kDone ? 1 : 0;
    skipped += o.state == SceneState::kSkipped ? 1 : 0;
    if (o.state == SceneState::kFailed) {
      ++failed;
      failures.push_back({{"id", (*scenes)[mine[k]].id}, {"error", o.error}});
    }
  }
  // Planned scenes per second of the whole run (skips are cheap and excluded).
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const std::string shard_text = std::to_string(shard->index) + "/" + std::to_string(shard->count);
  if (batch.json) {
    const json summary = {{"manifest", batch.manifest_path},
                          {"out", batch.out_dir},
                          {"shard", shard_text},
                          {"scenes", mine.size()},
                          {"done", done},
                          {"skipped", skipped},
                          {"failed", failed},
                          {"concurrency", threads},
                          {"elapsed_s", elapsed},
                          {"scenes_per_s", rate},
                          {"failures", failures}};
    out << summary.dump(2) << "\n";
  } else {
    char rate_text[64];
    std::snprintf(rate_text, sizeof rate_text, "%.2f s, %.2f scenes/s", elapsed, rate);
    out << "batch shard " << shard_text << ": " << mine.size() << " of " << scenes->size()
        << " scene(s): " << done << " done, " << skipped << " skipped, " << failed << " failed in "
        << rate_text << "\n";
  }
  return failed == 0 ? kExitOk : kExitRpcError;
}

}  // namespace graspd::graspctl
