#pragma once
// Any protobuf message as one line of JSON with the proto's field names
// (the robot commands' --json output). Pure.

#include <string>

#include <google/protobuf/message.h>

namespace graspd::graspctl {

// {"error": "JSON conversion failed"} when protobuf cannot convert it.
std::string ToJsonLine(const google::protobuf::Message& message);

}  // namespace graspd::graspctl
