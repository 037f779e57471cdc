#pragma once
// `graspctl batch`: plan grasps for every scene of a manifest (docs/batch.md),
// one result file per scene, idempotently.
//
//   graspctl --server ADDR batch --manifest FILE --out DIR [--data-dir DIR]
//       [--shard I/N | --shard-index-env VAR --shards N] [--concurrency C]
//       [--deadline-ms MS] [--json]
//
// --data-dir DIR: what a manifest's leading ${GRASPD_DATA_DIR} stands for
// (else $GRASPD_DATA_DIR / $GRASP_DATA_DIR; a manifest using it with none of
// them set is a usage error). Other relative paths are the manifest's folder's.
// --shard I/N: only the scenes whose index (0-based, manifest order) % N == I.
// --shard-index-env VAR --shards N: the same with I read from the environment
// variable VAR when the batch starts (a Kubernetes Indexed Job passes
// JOB_COMPLETION_INDEX); no shell is needed to expand it, and an unset or
// non-numeric VAR is an error naming it rather than a silent shard 0.
// --concurrency C: C PlanGrasps calls at once over one channel.
// Prints a line per scene (errors on stderr), then a summary; exit 1 when any
// scene failed.

#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct BatchArgs {
  std::string manifest_path;
  std::string out_dir;
  std::string data_dir;         // --data-dir; empty = from the environment
  int shard_index = 0;          // with --shard
  int shard_count = 1;          // 1 = every scene
  std::string shard_index_env;  // set: shard_index comes from this variable at run time
  int concurrency = 1;
  int deadline_ms = 120'000;  // per scene
  bool json = false;
};

AddedCommand AddBatchCommand(CLI::App& app, GraspctlArgs& args);
int RunBatch(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
