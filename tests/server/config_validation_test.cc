// Start-up validation of every config section, and the deprecated spellings of
// renamed keys (YAML keys and flags) with their warnings.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "server/config/config_deprecated_keys.h"
#include "server/config/config_fields.h"
#include "server/config/config_loader.h"
#include "server/config/config_sections.h"

namespace graspd::server {

void PrintTo(const DeprecatedName& d, std::ostream* os) {
  *os << d.old_name << " -> " << d.new_name;
}

namespace {

std::string SectionOf(const std::string& key) {
  const std::size_t dot = key.find('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

// "a.b.c: v" as nested YAML mappings.
std::string YamlFor(const std::string& key, const std::string& value) {
  std::string yaml;
  std::string indent;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    yaml.append(indent).append(key.substr(start, dot - start)).append(":\n");
    indent.append("  ");
    start = dot + 1;
  }
  return yaml.append(indent).append(key.substr(start)).append(": ").append(value).append("\n");
}

CommandLineOutcome Parse(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"graspd"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  return ParseServerCommandLine(static_cast<int>(argv.size()), argv.data());
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

bool IsKey(const std::string& key) {
  const auto& fields = ConfigFields();
  return std::any_of(fields.begin(), fields.end(),
                     [&](const ConfigField& f) { return key == f.key; });
}

// One value per section that the server cannot run with; the error names the key set.
struct BadValue {
  const char* key;
  const char* value;
};
const BadValue kBadValues[] = {
    {"listen_address", "localhost"},
    {"queue_capacity", "0"},
    {"keepalive_time_ms", "0"},
    {"log_level", "loud"},
    {"default_max_grasps", "0"},
    {"default_max_objects", "0"},
    {"segmentation_threads", "0"},
    {"scene_store.max_scene_bytes", "0"},
    {"limits.max_sessions", "0"},
    {"limits.session_idle_timeout_ms", "99"},
    {"default_gripper.max_opening_m", "-1"},
    {"demonstration.max_pending_frames", "0"},
    {"capture.default_view_count", "0"},
    {"robot.max_robots", "0"},
    {"planner.cluster_tolerance_m", "-1"},
    {"detector.confidence_threshold", "1.5"},
    {"detector.nms_iou_threshold", "-0.1"},
    {"segmentation.plane_distance_m", "-1"},
    {"segmentation.voxel_size_m", "-0.01"},
    {"segmentation.cylinder_distance_m", "0"},
    {"antipodal.num_samples", "0"},
    {"antipodal.min_points_in_closing_region", "0"},
    {"antipodal.friction_coefficient", "-0.5"},
    {"object_model.voxel_size_m", "-1"},
    {"generative.threads", "0"},
    {"tracking.min_seen", "0"},
    {"tls.client_ca_file", "ca.pem"},
    {"metrics.listen_address", "127.0.0.1:70000"},
};

TEST(ConfigValidationTest, EveryKeysSectionIsChecked) {
  std::set<std::string> sections;
  for (const ConfigSectionCheck& s : ConfigSectionChecks()) sections.insert(s.section);
  for (const ConfigField& f : ConfigFields()) {
    EXPECT_TRUE(sections.contains(SectionOf(f.key))) << f.key << ": no check for its section";
  }
}

TEST(ConfigValidationTest, EveryCheckedSectionHasABadValueHere) {
  std::set<std::string> tested;
  for (const BadValue& bad : kBadValues) tested.insert(SectionOf(bad.key));
  for (const ConfigSectionCheck& s : ConfigSectionChecks()) {
    if (s.check == nullptr) continue;
    EXPECT_TRUE(tested.contains(s.section)) << "section '" << s.section << "'";
  }
}

TEST(ConfigValidationTest, BadValueInAnySectionFailsNamingTheKey) {
  for (const BadValue& bad : kBadValues) {
    SCOPED_TRACE(std::string(bad.key) + " = " + bad.value);
    ASSERT_TRUE(IsKey(bad.key));
    Result<ServerConfig> parsed = ParseServerConfigYaml(YamlFor(bad.key, bad.value));
    ASSERT_TRUE(parsed.ok()) << parsed.error().ToString();
    const MaybeError e = ValidateServerConfig(*parsed);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(e->field, bad.key) << e->ToString();

    // The same value as a flag: graspd refuses to start, the key in the message.
    CommandLineOutcome out = Parse({FlagNameForKey(bad.key) + "=" + bad.value});
    EXPECT_FALSE(out.config.has_value());
    EXPECT_EQ(out.exit_code, 2);
    EXPECT_NE(out.message.find(std::string(bad.key) + ": "), std::string::npos) << out.message;
  }
}

TEST(ConfigValidationTest, CrossFieldErrorsNameARealKey) {
  ServerConfig c;
  c.tls.cert_file = "cert.pem";
  EXPECT_EQ(ValidateServerConfig(c)->field, "tls.key_file");
  c = {};
  c.robot.heartbeat_timeout_ms = c.robot.heartbeat_period_ms;
  EXPECT_EQ(ValidateServerConfig(c)->field, "robot.heartbeat_timeout_ms");
  c = {};
  c.detector.model_path = "yolo.weights";
  EXPECT_EQ(ValidateServerConfig(c)->field, "detector.names_path");
  c = {};
  c.demonstration.default_points_per_part = c.demonstration.max_points_per_part + 1;
  EXPECT_EQ(ValidateServerConfig(c)->field, "demonstration.default_points_per_part");
  c = {};
  c.object_model.restart_overlap = c.object_model.min_overlap + 0.1;
  ASSERT_TRUE(ValidateServerConfig(c).has_value());
  EXPECT_EQ(ValidateServerConfig(c)->field, "object_model.restart_overlap");
}

TEST(ConfigValidationTest, DeprecatedKeyTableIsConsistent) {
  std::set<std::string> old_keys;
  for (const DeprecatedConfigKey& d : DeprecatedConfigKeys()) {
    EXPECT_TRUE(IsKey(d.new_key)) << d.new_key;
    EXPECT_FALSE(IsKey(d.old_key)) << d.old_key << " is a current key";
    EXPECT_TRUE(old_keys.insert(d.old_key).second) << d.old_key << " twice";
  }
  EXPECT_TRUE(old_keys.contains("limits.max_grasps"));
}

// A value of `field` that differs from its default, as YAML and as a flag value.
std::string NonDefaultValue(const ConfigField& field) {
  ServerConfig defaults;
  return std::visit(
      [](auto* value) -> std::string {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>) {
          return *value ? "false" : "true";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return "renamed.yaml";
        } else if constexpr (std::is_same_v<T, LogFormat>) {
          return *value == LogFormat::kJson ? "text" : "json";
        } else {
          std::ostringstream text;
          text << +(*value + 1);
          return text.str();
        }
      },
      field.ref(defaults));
}

const ConfigField& FieldFor(const std::string& key) {
  const auto& fields = ConfigFields();
  return *std::find_if(fields.begin(), fields.end(),
                       [&](const ConfigField& f) { return key == f.key; });
}

void ExpectSameField(const ConfigField& field, ServerConfig& a, ServerConfig& b) {
  std::visit(
      [&](auto* from_a) {
        using Pointer = decltype(from_a);
        EXPECT_EQ(*from_a, *std::get<Pointer>(field.ref(b))) << field.key;
      },
      field.ref(a));
}

TEST(ConfigValidationTest, EveryOldYamlKeyStillWorksAndIsReported) {
  for (const DeprecatedConfigKey& d : DeprecatedConfigKeys()) {
    SCOPED_TRACE(d.old_key);
    const ConfigField& field = FieldFor(d.new_key);
    const std::string value = NonDefaultValue(field);
    std::vector<DeprecatedName> deprecated;
    Result<ServerConfig> old_spelling =
        ParseServerConfigYaml(YamlFor(d.old_key, value), {}, &deprecated);
    ASSERT_TRUE(old_spelling.ok()) << old_spelling.error().ToString();
    const std::vector<DeprecatedName> expected = {{d.old_key, d.new_key}};
    EXPECT_EQ(deprecated, expected);

    deprecated.clear();
    Result<ServerConfig> new_spelling =
        ParseServerConfigYaml(YamlFor(d.new_key, value), {}, &deprecated);
    ASSERT_TRUE(new_spelling.ok()) << new_spelling.error().ToString();
    EXPECT_TRUE(deprecated.empty());
    ServerConfig defaults;
    ExpectSameField(field, *old_spelling, *new_spelling);
    std::visit(
        [&](auto* set) {
          using Pointer = decltype(set);
          EXPECT_NE(*set, *std::get<Pointer>(field.ref(defaults))) << "value did not apply";
        },
        field.ref(*old_spelling));

    // Both spellings at once: an error naming the new key.
    const std::string section = SectionOf(d.old_key);
    const std::string both_yaml =
        !section.empty() && section == SectionOf(d.new_key)
            ? section + ":\n  " + std::string(d.old_key).substr(section.size() + 1) + ": " + value +
                  "\n  " + std::string(d.new_key).substr(section.size() + 1) + ": " + value + "\n"
            : YamlFor(d.old_key, value) + YamlFor(d.new_key, value);
    Result<ServerConfig> both = ParseServerConfigYaml(both_yaml);
    ASSERT_FALSE(both.ok()) << both_yaml;
    EXPECT_EQ(both.error().field, d.new_key) << both.error().ToString();
  }
}

TEST(ConfigValidationTest, OldFlagsStillWorkAndAreReportedOnce) {
  const std::string path =
      WriteTemp("graspd_deprecated_keys.yaml", "log:\n  level: debug\nlimits:\n  max_grasps: 5\n");
  CommandLineOutcome out =
      Parse({"--config", path, "--detector-weights", "a.weights", "--detector-names", "a.names",
             "--limits-max-objects", "7", "--log-format", "json"});
  ASSERT_TRUE(out.config.has_value()) << out.message;
  EXPECT_EQ(out.config->log_level, "debug");
  EXPECT_EQ(out.config->default_max_grasps, 5u);
  EXPECT_EQ(out.config->default_max_objects, 7u);
  EXPECT_EQ(out.config->detector.model_path, "a.weights");
  EXPECT_EQ(out.config->detector.names_path, "a.names");
  EXPECT_EQ(out.config->log_format, LogFormat::kJson);  // same flag as before: not deprecated
  const std::vector<DeprecatedName> expected = {
      {"log.level", "log_level"},
      {"limits.max_grasps", "default_max_grasps"},
      {"--limits-max-objects", "--default-max-objects"},
      {"--detector-weights", "--detector-model-path"},
      {"--detector-names", "--detector-names-path"},
  };
  EXPECT_EQ(out.deprecated, expected);

  CommandLineOutcome current = Parse({"--detector-model-path", "a.weights", "--detector-names-path",
                                      "a.names", "--default-max-grasps", "3"});
  ASSERT_TRUE(current.config.has_value()) << current.message;
  EXPECT_TRUE(current.deprecated.empty());
  EXPECT_EQ(current.config->default_max_grasps, 3u);
}

TEST(ConfigValidationTest, OldAndNewFlagTogetherIsAnError) {
  CommandLineOutcome out = Parse({"--limits-max-grasps", "3", "--default-max-grasps", "4"});
  EXPECT_FALSE(out.config.has_value());
  EXPECT_NE(out.exit_code, 0);
}

TEST(ConfigValidationTest, HelpListsTheDeprecatedFlags) {
  CommandLineOutcome out = Parse({"--help"});
  EXPECT_NE(out.message.find("Deprecated"), std::string::npos);
  EXPECT_NE(out.message.find("--detector-weights"), std::string::npos);
  EXPECT_NE(out.message.find("use --detector-model-path"), std::string::npos);
}

}  // namespace
}  // namespace graspd::server
