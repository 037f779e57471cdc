#include "client/graspctl/json_line.h"

#include <google/protobuf/util/json_util.h>

namespace graspd::graspctl {

std::string ToJsonLine(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(message, &json, options).ok()) {
    return "{\"error\": \"JSON conversion failed\"}";
  }
  return json;
}

}  // namespace graspd::graspctl
