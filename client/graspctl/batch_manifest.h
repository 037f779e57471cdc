#pragma once
// The scene list of `graspctl batch` (format: docs/batch.md). A YAML mapping
// with `scenes:` (a list; each has an `id` and either `cloud: FILE` (PCD/PLY)
// or `depth:` + `intrinsics:` [+ `color:`, `depth_scale:`], and optional
// `planner`, `target`, `gripper`, `max_grasps`) and optional `defaults:` (those
// options for every scene that does not set its own). Paths: a leading
// `${GRASPD_DATA_DIR}` (or `${GRASP_DATA_DIR}`) is replaced by the data folder,
// other relative paths resolve against the manifest's folder. Files are not
// opened here. Thread-safe (no shared state).

#include <string>
#include <string_view>
#include <vector>

#include "client/graspctl/plan_options.h"
#include "core/common/result.h"

namespace graspd::graspctl {

struct BatchScene {
  std::string id;  // [A-Za-z0-9_.-]{1,120}, unique; names DIR/<id>.json
  PlanArgs plan;   // scene source and planner options as for `graspctl plan`
};

// $GRASPD_DATA_DIR, else $GRASP_DATA_DIR, else "../shared/data" (relative to
// the working directory, as from the repository root).
std::string BatchDataDir();

// INVALID_ARGUMENT whose field is the key path ("scenes[2].cloud") for an
// unknown key, a wrong type, a duplicate or malformed id, a scene with no or
// two sources, or options that do not go together (as `graspctl plan` checks);
// field "manifest" for text that is not YAML or has no scenes.
Result<std::vector<BatchScene>> ParseBatchManifest(std::string_view yaml_text,
                                                   const std::string& manifest_dir,
                                                   const std::string& data_dir);

// Reads `path` and parses it with its folder and BatchDataDir(); errors name
// the file in the field ("FILE: scenes[2].cloud").
Result<std::vector<BatchScene>> LoadBatchManifest(const std::string& path);

}  // namespace graspd::graspctl
