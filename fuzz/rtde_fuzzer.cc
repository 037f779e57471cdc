// Bytes as an RTDE stream, read the way the bridge's client and the simulator's
// server read it: PackageParser over reads of varying size (the first input
// byte picks the read size), then each package's payload through every
// decoder that applies to its type (requests and replies). Invariants: the
// packages re-encoded are exactly the bytes consumed; a decoded message
// encodes to a payload that decodes to the same message; a data package
// decoded against the state recipe re-encodes to the same payload.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/check.h"
#include "robot_bridge/ur/rtde/rtde_data.h"
#include "robot_bridge/ur/rtde/rtde_protocol.h"

namespace rtde = graspd::ur::rtde;

namespace {

const std::vector<rtde::DataType>& StateRecipeTypes() {
  static const std::vector<rtde::DataType> types = [] {
    std::vector<rtde::DataType> out;
    for (const std::string& name : rtde::StateRecipe()) {
      out.push_back(*rtde::OutputVariableType(name));
    }
    return out;
  }();
  return types;
}

void DecodePayload(const rtde::Package& package) {
  const std::span<const std::uint8_t> payload(package.payload);
  switch (package.type) {
    case rtde::PackageType::kRequestProtocolVersion: {
      graspd::Result<std::uint16_t> version = rtde::DecodeProtocolVersionRequest(payload);
      if (version.ok()) {
        GRASPD_CHECK(*rtde::DecodeProtocolVersionRequest(
                         rtde::EncodeProtocolVersionRequest(*version)) == *version);
      }
      (void)rtde::DecodeAccepted(payload);
      break;
    }
    case rtde::PackageType::kGetUrControlVersion: {
      graspd::Result<rtde::ControllerVersion> version = rtde::DecodeControllerVersion(payload);
      if (version.ok()) {
        graspd::Result<rtde::ControllerVersion> again =
            rtde::DecodeControllerVersion(rtde::EncodeControllerVersion(*version));
        GRASPD_CHECK(again.ok() && again->ToString() == version->ToString());
      }
      break;
    }
    case rtde::PackageType::kTextMessage: {
      graspd::Result<rtde::TextMessage> text = rtde::DecodeTextMessage(payload);
      if (text.ok()) {
        graspd::Result<rtde::TextMessage> again =
            rtde::DecodeTextMessage(rtde::EncodeTextMessage(*text));
        GRASPD_CHECK(again.ok() && again->message == text->message &&
                     again->source == text->source && again->level == text->level);
      }
      break;
    }
    case rtde::PackageType::kSetupOutputs:
    case rtde::PackageType::kSetupInputs: {
      graspd::Result<rtde::OutputSetupRequest> outputs = rtde::DecodeOutputSetupRequest(payload);
      if (outputs.ok()) {
        graspd::Result<rtde::OutputSetupRequest> again =
            rtde::DecodeOutputSetupRequest(rtde::EncodeOutputSetupRequest(*outputs));
        GRASPD_CHECK(again.ok() && again->names == outputs->names);
      }
      const std::vector<std::string> inputs = rtde::DecodeInputSetupRequest(payload);
      GRASPD_CHECK(rtde::DecodeInputSetupRequest(rtde::EncodeInputSetupRequest(inputs)) == inputs);
      graspd::Result<rtde::SetupReply> reply = rtde::DecodeSetupReply(payload);
      if (reply.ok()) {
        graspd::Result<rtde::SetupReply> again =
            rtde::DecodeSetupReply(rtde::EncodeSetupReply(*reply));
        GRASPD_CHECK(again.ok() && again->recipe_id == reply->recipe_id &&
                     again->types == reply->types);
      }
      break;
    }
    case rtde::PackageType::kDataPackage: {
      std::uint8_t recipe_id = 0;
      graspd::Result<std::vector<rtde::Value>> values =
          rtde::DecodeDataPackage(payload, StateRecipeTypes(), &recipe_id);
      if (values.ok()) {
        GRASPD_CHECK(rtde::EncodeDataPackage(recipe_id, *values) == package.payload);
      }
      break;
    }
    case rtde::PackageType::kStart:
    case rtde::PackageType::kPause:
      (void)rtde::DecodeAccepted(payload);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t read_size = 1 + data[0] % 64;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  rtde::PackageParser parser;
  std::vector<std::uint8_t> reencoded;
  for (std::size_t at = 0; at < stream.size(); at += read_size) {
    parser.Feed(stream.subspan(at, std::min(read_size, stream.size() - at)));
    for (;;) {
      graspd::Result<std::optional<rtde::Package>> next = parser.Next();
      if (!next.ok()) return 0;  // unrecoverable framing: the connection is closed
      if (!*next) break;
      DecodePayload(**next);
      const std::vector<std::uint8_t> bytes = rtde::EncodePackage((*next)->type, (*next)->payload);
      reencoded.insert(reencoded.end(), bytes.begin(), bytes.end());
    }
  }
  GRASPD_CHECK(reencoded.size() + parser.buffered() == stream.size());
  GRASPD_CHECK(std::equal(reencoded.begin(), reencoded.end(), stream.begin()));
  return 0;
}
