// YAML → ServerConfig through the field table (config_fields.h) and the
// deprecated spellings of renamed keys (config_deprecated_keys.h).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include "server/config/config_deprecated_keys.h"
#include "server/config/config_fields.h"
#include "server/config/config_loader.h"

namespace graspd::server {
namespace {

template <typename T>
const char* TypeName() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) return "a non-negative integer";
  if constexpr (std::is_integral_v<T>) return "an integer";
  if constexpr (std::is_floating_point_v<T>) return "a number";
  return "a string";
}

MaybeError ReadScalar(const YAML::Node& node, const std::string& key, ConfigFieldRef ref) {
  if (!node.IsScalar()) return InvalidArgument(key, "expected a scalar value");
  const std::string text = node.Scalar();
  return std::visit(
      [&](auto* out) -> MaybeError {
        using T = std::remove_pointer_t<decltype(out)>;
        if constexpr (std::is_same_v<T, LogFormat>) {
          if (text == "text") {
            *out = LogFormat::kText;
          } else if (text == "json") {
            *out = LogFormat::kJson;
          } else {
            return InvalidArgument(key, "expected text or json, got '" + text + "'");
          }
          return std::nullopt;
        } else {
          if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
            if (!text.empty() && text[0] == '-') {
              return InvalidArgument(
                  key, std::string("expected ") + TypeName<T>() + ", got '" + text + "'");
            }
          }
          try {
            *out = node.as<T>();
          } catch (const YAML::Exception&) {
            return InvalidArgument(
                key, std::string("expected ") + TypeName<T>() + ", got '" + text + "'");
          }
          return std::nullopt;
        }
      },
      ref);
}

// A key as it may be spelled in the file: a field's key, or a deprecated one.
struct KeySpelling {
  const ConfigField* field;
  const char* replaced_by;  // the field's key when this spelling is deprecated, else nullptr
};

std::map<std::string, KeySpelling> KeySpellings() {
  std::map<std::string, KeySpelling> keys;
  std::map<std::string, const ConfigField*> by_key;
  for (const ConfigField& f : ConfigFields()) {
    keys.emplace(f.key, KeySpelling{&f, nullptr});
    by_key.emplace(f.key, &f);
  }
  for (const DeprecatedConfigKey& d : DeprecatedConfigKeys()) {
    keys.emplace(d.old_key, KeySpelling{by_key.at(d.new_key), d.new_key});
  }
  return keys;
}

struct ApplyState {
  const std::map<std::string, KeySpelling>& keys;
  ServerConfig& config;
  std::map<const ConfigField*, std::string> spelled;  // fields set so far, key as written
  std::vector<DeprecatedName> deprecated;
};

MaybeError SetLeaf(const YAML::Node& value, const std::string& key, const KeySpelling& spelling,
                   ApplyState& state) {
  auto [it, first] = state.spelled.emplace(spelling.field, key);
  if (!first && it->second != key) {
    return InvalidArgument(spelling.field->key, std::string("given both as '")
                                                    .append(it->second)
                                                    .append("' and as '")
                                                    .append(key)
                                                    .append("'; use only '")
                                                    .append(spelling.field->key)
                                                    .append("'"));
  }
  if (spelling.replaced_by != nullptr) {
    DeprecatedName use{key, spelling.replaced_by};
    if (std::find(state.deprecated.begin(), state.deprecated.end(), use) ==
        state.deprecated.end()) {
      state.deprecated.push_back(std::move(use));
    }
  }
  return ReadScalar(value, key, spelling.field->ref(state.config));
}

// Walks a mapping, resolving every leaf against the key spellings.
MaybeError Apply(const YAML::Node& map, const std::string& prefix, ApplyState& state) {
  const std::map<std::string, KeySpelling>& fields = state.keys;
  for (const auto& entry : map) {
    // A complex key ("? [a, b]: 1") is a mapping or sequence, not a name: as<std::string>()
    // would throw (found by fuzz/server_config_fuzzer).
    if (!entry.first.IsScalar()) {
      return InvalidArgument(prefix.empty() ? "config" : prefix.substr(0, prefix.size() - 1),
                             "every key must be a plain name");
    }
    const std::string key = prefix + entry.first.Scalar();
    if (auto it = fields.find(key); it != fields.end()) {
      if (auto e = SetLeaf(entry.second, key, it->second, state)) return e;
      continue;
    }
    const std::string section = key + ".";
    auto next = fields.lower_bound(section);
    const bool is_section = next != fields.end() && next->first.starts_with(section);
    if (!is_section) return InvalidArgument("config", "unknown key '" + key + "'");
    if (!entry.second.IsMap()) return InvalidArgument(key, "expected a mapping");
    if (auto e = Apply(entry.second, section, state)) return e;
  }
  return std::nullopt;
}

}  // namespace

Result<ServerConfig> ParseServerConfigYaml(std::string_view yaml_text, const ServerConfig& base,
                                           std::vector<DeprecatedName>* deprecated) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    return InvalidArgument("config", std::string("not valid YAML: ") + e.what());
  }
  ServerConfig config = base;
  if (root.IsNull()) return config;  // an empty file keeps every default
  if (!root.IsMap()) return InvalidArgument("config", "the top level must be a mapping");
  static const std::map<std::string, KeySpelling> kKeys = KeySpellings();
  ApplyState state{kKeys, config, {}, {}};
  if (auto e = Apply(root, "", state)) return *e;
  if (deprecated != nullptr) {
    deprecated->insert(deprecated->end(), state.deprecated.begin(), state.deprecated.end());
  }
  return config;
}

Result<ServerConfig> LoadServerConfigFile(const std::string& path,
                                          std::vector<DeprecatedName>* deprecated) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument("config", "cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  Result<ServerConfig> config = ParseServerConfigYaml(text.str(), {}, deprecated);
  if (!config.ok()) {
    Error e = config.error();
    e.message = path + ": " + e.message;
    return e;
  }
  return config;
}

}  // namespace graspd::server
