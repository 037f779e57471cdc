#include "server/security/token_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "core/common/secret_file.h"

namespace graspd::server {
namespace {

Result<Role> ParseRole(const std::string& text) {
  if (text == "planner") return Role::kPlanner;
  if (text == "operator") return Role::kOperator;
  if (text == "bridge") return Role::kBridge;
  return InvalidArgument("", "unknown role '" + text + "' (expected planner, operator or bridge)");
}

Result<std::string> RequiredString(const YAML::Node& entry, const std::string& key,
                                   const std::string& field) {
  const YAML::Node value = entry[key];
  if (!value) return InvalidArgument(field, "missing");
  if (!value.IsScalar() || value.Scalar().empty()) {
    return InvalidArgument(field, "expected a non-empty string");
  }
  return value.Scalar();
}

// `robots`: absent = every robot; else a non-empty list of unique names.
Result<std::optional<std::vector<std::string>>> ParseRobots(const YAML::Node& entry,
                                                            const std::string& field) {
  const YAML::Node list = entry["robots"];
  if (!list) return std::optional<std::vector<std::string>>();
  if (!list.IsSequence() || list.size() == 0) {
    return InvalidArgument(field,
                           "expected a non-empty list of robot names (omit the key for "
                           "every robot)");
  }
  std::vector<std::string> robots;
  for (const YAML::Node& robot : list) {
    if (!robot.IsScalar() || robot.Scalar().empty()) {
      return InvalidArgument(field, "expected robot names");
    }
    if (std::find(robots.begin(), robots.end(), robot.Scalar()) != robots.end()) {
      return InvalidArgument(field, "robot '" + robot.Scalar() + "' listed twice");
    }
    robots.push_back(robot.Scalar());
  }
  return std::optional<std::vector<std::string>>(std::move(robots));
}

Result<ClientToken> ParseEntry(const YAML::Node& entry, const std::string& where) {
  if (!entry.IsMap()) return InvalidArgument(where, "expected a mapping with name, token, roles");
  for (const auto& kv : entry) {
    const std::string key = kv.first.Scalar();
    if (key != "name" && key != "token" && key != "roles" && key != "robots") {
      return InvalidArgument(where + "." + key,
                             "unknown key (expected name, token, roles, robots)");
    }
  }
  ClientToken client;
  Result<std::string> name = RequiredString(entry, "name", where + ".name");
  if (!name.ok()) return name.error();
  client.name = std::move(name).value();
  Result<std::string> token = RequiredString(entry, "token", where + ".token");
  if (!token.ok()) return token.error();
  client.token = std::move(token).value();
  if (client.token.size() < kMinTokenLength) {
    return InvalidArgument(where + ".token", "shorter than " + std::to_string(kMinTokenLength) +
                                                 " characters (use e.g. openssl rand -hex 32)");
  }
  const YAML::Node roles = entry["roles"];
  if (!roles) return InvalidArgument(where + ".roles", "missing");
  if (!roles.IsSequence() || roles.size() == 0) {
    return InvalidArgument(where + ".roles", "expected a non-empty list of roles");
  }
  for (const YAML::Node& role_node : roles) {
    if (!role_node.IsScalar()) return InvalidArgument(where + ".roles", "expected role names");
    Result<Role> role = ParseRole(role_node.Scalar());
    if (!role.ok()) return InvalidArgument(where + ".roles", role.error().message);
    for (Role seen : client.roles) {
      if (seen == *role) {
        return InvalidArgument(where + ".roles",
                               std::string("role '") + RoleName(*role) + "' listed twice");
      }
    }
    client.roles.push_back(*role);
  }
  Result<std::optional<std::vector<std::string>>> robots = ParseRobots(entry, where + ".robots");
  if (!robots.ok()) return robots.error();
  client.robots = std::move(robots).value();
  return client;
}

}  // namespace

const char* RoleName(Role role) {
  switch (role) {
    case Role::kPlanner:
      return "planner";
    case Role::kOperator:
      return "operator";
    case Role::kBridge:
      return "bridge";
  }
  return "unknown";
}

Result<std::vector<ClientToken>> ParseTokenFile(const std::string& yaml_text,
                                                const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    // e.mark locates the problem; the message never echoes the file (tokens).
    return InvalidArgument(source, "not valid YAML (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!root.IsMap() || !root["tokens"]) {
    return InvalidArgument(source, "expected a mapping with a 'tokens' list");
  }
  const YAML::Node list = root["tokens"];
  if (!list.IsSequence() || list.size() == 0) {
    return InvalidArgument(source + ": tokens", "expected a non-empty list");
  }
  std::vector<ClientToken> clients;
  std::set<std::string> names;
  std::set<std::string> tokens;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = source + ": tokens[" + std::to_string(i) + "]";
    Result<ClientToken> client = ParseEntry(list[i], where);
    if (!client.ok()) return client.error();
    if (!names.insert(client->name).second) {
      return InvalidArgument(where + ".name", "duplicate name '" + client->name + "'");
    }
    if (!tokens.insert(client->token).second) {
      return InvalidArgument(where + ".token", "same token as an earlier entry");
    }
    clients.push_back(std::move(client).value());
  }
  return clients;
}

Result<std::vector<ClientToken>> LoadTokenFile(const std::string& path, const std::string& source) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(source, "cannot read '" + path + "'");
  if (std::optional<std::string> problem = SecretFileProblem(path)) {
    return InvalidArgument(source, *problem);
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTokenFile(text.str(), source);
}

}  // namespace graspd::server
