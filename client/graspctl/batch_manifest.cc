#include "client/graspctl/batch_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "client/graspctl/number_list.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kDataPrefixes[] = {"${GRASPD_DATA_DIR}", "${GRASP_DATA_DIR}"};

// Options a scene or `defaults:` may set; `source` keys only on a scene.
const std::set<std::string> kOptionKeys = {"planner", "target", "gripper", "max_grasps",
                                           "depth_scale"};
const std::set<std::string> kSourceKeys = {"id", "cloud", "depth", "color", "intrinsics"};

// `field` names the key in the error when `text` needs a data folder and none was given.
Result<std::string> ResolvePath(const std::string& text, const std::string& manifest_dir,
                                const std::optional<std::string>& data_dir,
                                const std::string& field) {
  for (std::string_view prefix : kDataPrefixes) {
    if (text.starts_with(prefix)) {
      if (!data_dir) {
        std::string why(prefix);
        why.append(
            " needs the data folder: pass --data-dir DIR or set GRASPD_DATA_DIR (there is no "
            "default)");
        return InvalidArgument(field, why);
      }
      std::string rest = text.substr(prefix.size());
      while (rest.starts_with('/')) rest.erase(0, 1);
      return (fs::path(*data_dir) / rest).string();
    }
  }
  const fs::path path(text);
  return path.is_absolute() ? text : (fs::path(manifest_dir) / path).string();
}

bool ValidId(const std::string& id) {
  if (id.empty() || id.size() > 120 || id.front() == '.' || id.ends_with(".error")) return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// Reads a scalar of type T at map[key] into *out when present.
template <typename T>
MaybeError ReadScalar(const YAML::Node& map, const std::string& key, const std::string& field,
                      T* out) {
  const YAML::Node node = map[key];
  if (!node) return std::nullopt;
  if (!node.IsScalar()) return InvalidArgument(field, "must be a single value");
  try {
    *out = node.as<T>();
  } catch (const YAML::Exception&) {
    return InvalidArgument(field, "has the wrong type ('" + node.Scalar() + "')");
  }
  return std::nullopt;
}

// planner, target, gripper, max_grasps, depth_scale from `map` onto `plan`.
MaybeError ReadOptions(const YAML::Node& map, const std::string& where, PlanArgs& plan) {
  if (MaybeError e = ReadScalar(map, "planner", where + ".planner", &plan.planner)) return e;
  if (plan.planner != "auto" && plan.planner != "box" && plan.planner != "antipodal" &&
      plan.planner != "generative") {
    return InvalidArgument(where + ".planner", "must be auto, box, antipodal or generative, got '" +
                                                   plan.planner + "'");
  }
  if (MaybeError e = ReadScalar(map, "target", where + ".target", &plan.target)) return e;
  std::int64_t max_grasps = plan.max_grasps;
  if (MaybeError e = ReadScalar(map, "max_grasps", where + ".max_grasps", &max_grasps)) return e;
  if (max_grasps < 0 || max_grasps > 1'000'000) {
    return InvalidArgument(where + ".max_grasps", "must be in [0, 1000000]");
  }
  plan.max_grasps = static_cast<std::uint32_t>(max_grasps);
  if (MaybeError e =
          ReadScalar(map, "depth_scale", where + ".depth_scale", &plan.scene.depth_scale_m)) {
    return e;
  }
  if (!(plan.scene.depth_scale_m > 0)) {
    return InvalidArgument(where + ".depth_scale", "must be a positive number (metres per unit)");
  }
  if (const YAML::Node g = map["gripper"]) {
    std::string text;
    if (g.IsSequence()) {
      for (std::size_t i = 0; i < g.size(); ++i) text += (i ? "," : "") + g[i].as<std::string>();
    } else if (g.IsScalar()) {
      text = g.Scalar();
    } else {
      return InvalidArgument(where + ".gripper", "must be a list of numbers");
    }
    std::string why;
    std::optional<std::vector<double>> v = ParseNumberList(text, 1, 6, &why);
    if (!v) return InvalidArgument(where + ".gripper", why);
    for (double x : *v) {
      if (x < 0) return InvalidArgument(where + ".gripper", "values must be >= 0");
    }
    plan.gripper = *v;
  }
  return std::nullopt;
}

MaybeError CheckKeys(const YAML::Node& map, const std::string& where, bool scene) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (kOptionKeys.contains(key) || (scene && kSourceKeys.contains(key))) continue;
    return InvalidArgument(where + "." + key, "unknown key");
  }
  return std::nullopt;
}

// The checks `graspctl plan` makes on its scene options.
MaybeError CheckSource(const PlanArgs& plan, const std::string& where) {
  const SceneSource& s = plan.scene;
  if (s.cloud_path.empty() == s.depth_path.empty()) {
    return InvalidArgument(where, "needs exactly one of cloud or depth");
  }
  if (!s.cloud_path.empty()) {
    if (Result<CloudFileFormat> f = CloudFormatFromPath(s.cloud_path); !f.ok()) {
      return InvalidArgument(where + ".cloud", f.error().ToString());
    }
  }
  if (!s.depth_path.empty() && s.intrinsics_path.empty()) {
    return InvalidArgument(where + ".intrinsics", "needed with depth");
  }
  if (s.depth_path.empty() && (!s.color_path.empty() || !s.intrinsics_path.empty())) {
    return InvalidArgument(where, "color and intrinsics need depth");
  }
  if (!plan.target.empty() && s.color_path.empty()) {
    return InvalidArgument(where + ".target", "needs depth and color (the detector looks at it)");
  }
  if (plan.planner == "generative" && s.depth_path.empty()) {
    return InvalidArgument(where + ".planner", "generative needs depth");
  }
  return std::nullopt;
}

Result<BatchScene> ReadScene(const YAML::Node& node, const std::string& where,
                             const PlanArgs& defaults, const std::string& manifest_dir,
                             const std::optional<std::string>& data_dir) {
  if (!node.IsMap()) return InvalidArgument(where, "must be a mapping with id and cloud or depth");
  if (MaybeError e = CheckKeys(node, where, true)) return *e;
  BatchScene scene;
  scene.plan = defaults;
  if (MaybeError e = ReadScalar(node, "id", where + ".id", &scene.id)) return *e;
  if (!ValidId(scene.id)) {
    return InvalidArgument(where + ".id",
                           "must be letters, digits, '_', '-', '.', not start with '.' nor end "
                           "with '.error', got '" +
                               scene.id + "'");
  }
  SceneSource& s = scene.plan.scene;
  const std::pair<const char*, std::string*> paths[] = {{"cloud", &s.cloud_path},
                                                        {"depth", &s.depth_path},
                                                        {"color", &s.color_path},
                                                        {"intrinsics", &s.intrinsics_path}};
  for (const auto& [key, out] : paths) {
    const std::string field = where + "." + key;
    if (MaybeError e = ReadScalar(node, key, field, out)) return *e;
    if (out->empty()) continue;
    Result<std::string> resolved = ResolvePath(*out, manifest_dir, data_dir, field);
    if (!resolved.ok()) return resolved.error();
    *out = std::move(resolved).value();
  }
  if (MaybeError e = ReadOptions(node, where, scene.plan)) return *e;
  if (MaybeError e = CheckSource(scene.plan, where)) return *e;
  return scene;
}

}  // namespace

std::optional<std::string> BatchDataDir() {
  for (const char* name : {"GRASPD_DATA_DIR", "GRASP_DATA_DIR"}) {
    if (const char* env = std::getenv(name); env != nullptr && env[0] != '\0') {
      return std::string(env);
    }
  }
  return std::nullopt;
}

Result<std::vector<BatchScene>> ParseBatchManifest(std::string_view yaml_text,
                                                   const std::string& manifest_dir,
                                                   const std::optional<std::string>& data_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    return InvalidArgument("manifest", std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap()) return InvalidArgument("manifest", "must be a mapping with a scenes list");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "scenes" && key != "defaults") return InvalidArgument(key, "unknown key");
  }
  PlanArgs defaults;
  if (const YAML::Node d = root["defaults"]) {
    if (!d.IsMap()) return InvalidArgument("defaults", "must be a mapping");
    if (MaybeError e = CheckKeys(d, "defaults", false)) return *e;
    if (MaybeError e = ReadOptions(d, "defaults", defaults)) return *e;
  }
  const YAML::Node list = root["scenes"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    return InvalidArgument("scenes", "must be a non-empty list");
  }
  std::vector<BatchScene> scenes;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "scenes[" + std::to_string(i) + "]";
    Result<BatchScene> scene = ReadScene(list[i], where, defaults, manifest_dir, data_dir);
    if (!scene.ok()) return scene.error();
    if (!ids.insert(scene->id).second) {
      return InvalidArgument(where + ".id", "duplicate id '" + scene->id + "'");
    }
    scenes.push_back(std::move(scene).value());
  }
  return scenes;
}

Result<std::vector<BatchScene>> LoadBatchManifest(const std::string& path,
                                                  const std::optional<std::string>& data_dir) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  Result<std::vector<BatchScene>> scenes = ParseBatchManifest(*text, dir, data_dir);
  if (!scenes.ok()) {
    Error e = scenes.error();
    e.field = path + ": " + e.field;
    return e;
  }
  return scenes;
}

}  // namespace graspd::graspctl
