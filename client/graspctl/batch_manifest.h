#pragma once
// The scene list of `graspctl batch` (format: docs/batch.md). A YAML mapping
// with `scenes:` (a list; each has an `id` and either `cloud: FILE` (PCD/PLY)
// or `depth:` + `intrinsics:` [+ `color:`, `depth_scale:`], and optional
// `planner`, `target`, `gripper`, `max_grasps`) and optional `defaults:` (those
// options for every scene that does not set its own). Paths: a leading
// `${GRASPD_DATA_DIR}` (or `${GRASP_DATA_DIR}`) is replaced by the data folder
// the caller gave (--data-dir or the environment; there is no built-in
// default), other relative paths resolve against the manifest's folder, and
// absolute paths are kept. Files are not opened here. Thread-safe (no shared state).

#include <optional>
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

// $GRASPD_DATA_DIR, else $GRASP_DATA_DIR, else none (empty values count as
// unset). No development-layout fallback: a client installed elsewhere must
// not quietly read some ../shared/data of its working directory.
std::optional<std::string> BatchDataDir();

// INVALID_ARGUMENT whose field is the key path ("scenes[2].cloud") for an
// unknown key, a wrong type, a duplicate or malformed id, a scene with no or
// two sources, options that do not go together (as `graspctl plan` checks), or
// a `${GRASPD_DATA_DIR}` path when `data_dir` is none; field "manifest" for
// text that is not YAML or has no scenes.
Result<std::vector<BatchScene>> ParseBatchManifest(std::string_view yaml_text,
                                                   const std::string& manifest_dir,
                                                   const std::optional<std::string>& data_dir);

// Reads `path` and parses it with its folder and `data_dir` (graspctl batch:
// --data-dir, else BatchDataDir()); errors name the file in the field
// ("FILE: scenes[2].cloud").
Result<std::vector<BatchScene>> LoadBatchManifest(const std::string& path,
                                                  const std::optional<std::string>& data_dir);

}  // namespace graspd::graspctl
