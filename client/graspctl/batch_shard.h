#pragma once
// Which scenes of a batch this process plans: those whose manifest index
// % count == index. The index comes from --shard I/N or, with
// --shard-index-env VAR, from the environment when the batch starts (a
// Kubernetes Indexed Job sets JOB_COMPLETION_INDEX in each pod).

#include <cstddef>
#include <vector>

#include "client/graspctl/commands/batch_command.h"
#include "core/common/result.h"

namespace graspd::graspctl {

struct BatchShard {
  int index = 0;  // in [0, count)
  int count = 1;
};

// INVALID_ARGUMENT naming the variable when it is unset, not a whole number,
// or not in [0, count).
Result<BatchShard> ResolveBatchShard(const BatchArgs& args);

// The indices in [0, scene_count) that belong to `shard`, ascending.
std::vector<std::size_t> ShardSceneIndices(std::size_t scene_count, const BatchShard& shard);

}  // namespace graspd::graspctl
