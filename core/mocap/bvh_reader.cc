// ReadBvh: a recursive-descent HIERARCHY parser (depth-limited) and a
// counted MOTION block.
#include <array>
#include <cmath>
#include <utility>

#include "core/mocap/bvh.h"
#include "core/mocap/bvh_tokens.h"

namespace graspd {
namespace {

using mocap_internal::BvhToken;
using mocap_internal::BvhTokens;
using mocap_internal::ParseDouble;

constexpr int kMaxDepth = 128;
constexpr std::size_t kMaxFrames = 10'000'000;

struct ChannelName {
  std::string_view name;
  BvhChannel channel;
};
constexpr std::array<ChannelName, 6> kChannelNames = {{
    {"Xposition", BvhChannel::kXposition},
    {"Yposition", BvhChannel::kYposition},
    {"Zposition", BvhChannel::kZposition},
    {"Xrotation", BvhChannel::kXrotation},
    {"Yrotation", BvhChannel::kYrotation},
    {"Zrotation", BvhChannel::kZrotation},
}};

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& field) : tokens_(bytes), field_(field) {}

  Result<BvhMotion> Parse() {
    if (auto e = Expect("HIERARCHY")) return *e;
    while (tokens_.Peek().text == "ROOT") {
      tokens_.Next();
      if (auto e = ParseJoint(-1, 0)) return *e;
    }
    if (motion_.joints.empty()) return Fail(tokens_.Peek(), "expected ROOT");
    if (auto e = ParseMotion()) return *e;
    return std::move(motion_);
  }

 private:
  Error Fail(const BvhToken& at, const std::string& why) const {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + string.
    std::string message = "line ";
    message.append(std::to_string(at.line)).append(": ").append(why).append(" (at ");
    if (at.text.empty()) {
      message.append("end of input)");
    } else {
      message.append("'").append(at.text.substr(0, 32)).append("')");
    }
    return InvalidArgument(field_, std::move(message));
  }

  MaybeError Expect(std::string_view word) {
    const BvhToken t = tokens_.Next();
    if (t.text != word) return Fail(t, "expected " + std::string(word));
    return std::nullopt;
  }

  MaybeError ReadVector(Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      const BvhToken t = tokens_.Next();
      if (!ParseDouble(t.text, v[i])) return Fail(t, "expected a finite number");
    }
    return std::nullopt;
  }

  MaybeError ReadChannels(BvhJoint& joint) {
    const BvhToken count_token = tokens_.Next();
    double count = 0;
    if (!ParseDouble(count_token.text, count) || count < 0 || count > 6 ||
        count != std::floor(count)) {
      return Fail(count_token, "CHANNELS count must be 0 to 6");
    }
    for (int i = 0; i < static_cast<int>(count); ++i) {
      const BvhToken t = tokens_.Next();
      const ChannelName* found = nullptr;
      for (const ChannelName& c : kChannelNames) {
        if (t.text == c.name) found = &c;
      }
      if (found == nullptr) {
        return Fail(t, "CHANNELS " + std::to_string(static_cast<int>(count)) + " lists only " +
                           std::to_string(i) + " channel names");
      }
      for (BvhChannel seen : joint.channels) {
        if (seen == found->channel) return Fail(t, "channel listed twice");
      }
      joint.channels.push_back(found->channel);
    }
    return std::nullopt;
  }

  // After ROOT/JOINT: name { OFFSET .. [CHANNELS ..] children }.
  MaybeError ParseJoint(int parent, int depth) {
    if (depth > kMaxDepth) return Fail(tokens_.Peek(), "joints nested too deeply");
    const BvhToken name = tokens_.Next();
    if (name.text.empty() || name.text == "{") return Fail(name, "expected a joint name");
    BvhJoint joint;
    joint.name = std::string(name.text);
    joint.parent = parent;
    if (auto e = Expect("{")) return e;
    if (auto e = Expect("OFFSET")) return e;
    if (auto e = ReadVector(joint.offset)) return e;
    if (tokens_.Peek().text == "CHANNELS") {
      tokens_.Next();
      if (auto e = ReadChannels(joint)) return e;
    }
    joint.first_channel = motion_.channels_per_frame;
    motion_.channels_per_frame += joint.channels.size();
    const int index = static_cast<int>(motion_.joints.size());
    motion_.joints.push_back(std::move(joint));
    while (true) {
      const BvhToken t = tokens_.Next();
      if (t.text == "}") return std::nullopt;
      if (t.text == "JOINT") {
        if (auto e = ParseJoint(index, depth + 1)) return e;
      } else if (t.text == "End") {
        if (auto e = ParseEndSite(index)) return e;
      } else {
        return Fail(t, "expected JOINT, End Site or }");
      }
    }
  }

  MaybeError ParseEndSite(int joint) {
    if (auto e = Expect("Site")) return e;
    const BvhToken at = tokens_.Peek();
    if (motion_.joints[joint].end_site) return Fail(at, "a second End Site");
    if (auto e = Expect("{")) return e;
    if (auto e = Expect("OFFSET")) return e;
    Eigen::Vector3d offset;
    if (auto e = ReadVector(offset)) return e;
    if (auto e = Expect("}")) return e;
    motion_.joints[joint].end_site = offset;
    return std::nullopt;
  }

  MaybeError ParseMotion() {
    if (auto e = Expect("MOTION")) return e;
    if (auto e = Expect("Frames:")) return e;
    const BvhToken frames = tokens_.Next();
    double n = 0;
    if (!ParseDouble(frames.text, n) || n < 0 || n != std::floor(n) || n > kMaxFrames) {
      return Fail(frames, "Frames must be a whole number from 0 to 10^7");
    }
    if (auto e = Expect("Frame")) return e;
    if (auto e = Expect("Time:")) return e;
    const BvhToken time = tokens_.Next();
    if (!ParseDouble(time.text, motion_.frame_time_s) || motion_.frame_time_s <= 0) {
      return Fail(time, "Frame Time must be a positive number of seconds");
    }
    motion_.num_frames = static_cast<std::size_t>(n);
    const std::size_t expected = motion_.num_frames * motion_.channels_per_frame;
    // Every value takes at least two bytes ("0 "), so a count the input
    // cannot hold is refused before reserving memory for it.
    if (expected > tokens_.bytes_left() / 2 + 1) {
      return Fail(tokens_.Peek(), "truncated: Frames " + std::to_string(motion_.num_frames) +
                                      " x " + std::to_string(motion_.channels_per_frame) +
                                      " channels do not fit in the remaining input");
    }
    motion_.values.reserve(expected);
    for (std::size_t i = 0; i < expected; ++i) {
      const BvhToken t = tokens_.Next();
      double v = 0;
      if (t.text.empty()) {
        return Fail(t, "truncated: " + std::to_string(i) + " of " + std::to_string(expected) +
                           " values (frame " + std::to_string(i / motion_.channels_per_frame) +
                           ")");
      }
      if (!ParseDouble(t.text, v)) return Fail(t, "expected a finite number");
      motion_.values.push_back(v);
    }
    motion_.declared_frames = motion_.num_frames;
    if (auto e = ReadExtraRow()) return e;
    const BvhToken extra = tokens_.Next();
    if (!extra.text.empty()) {
      return Fail(extra, "more values than Frames x channels (" + std::to_string(expected) + ")");
    }
    return std::nullopt;
  }

  // Leap Motion exporters write one whole row more than Frames (a leading
  // rest pose of zeros); one such row is kept, anything else is an error.
  MaybeError ReadExtraRow() {
    if (tokens_.Peek().text.empty() || motion_.channels_per_frame == 0) return std::nullopt;
    for (std::size_t c = 0; c < motion_.channels_per_frame; ++c) {
      const BvhToken t = tokens_.Next();
      double v = 0;
      if (t.text.empty()) {
        return Fail(t, "more values than Frames x channels, but not a whole extra row");
      }
      if (!ParseDouble(t.text, v)) return Fail(t, "expected a finite number");
      motion_.values.push_back(v);
    }
    ++motion_.num_frames;
    return std::nullopt;
  }

  BvhTokens tokens_;
  const std::string& field_;
  BvhMotion motion_;
};

}  // namespace

Result<BvhMotion> ReadBvh(std::string_view bytes, const std::string& field_prefix) {
  if (bytes.empty()) return InvalidArgument(field_prefix, "empty BVH");
  return Parser(bytes, field_prefix).Parse();
}

}  // namespace graspd
