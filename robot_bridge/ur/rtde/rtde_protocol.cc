#include "robot_bridge/ur/rtde/rtde_protocol.h"

#include <bit>
#include <cstring>

#include "core/common/check.h"

namespace graspd::ur::rtde {
namespace {

Error Malformed(const char* message_name, const std::string& why) {
  return InvalidArgument(message_name, why);
}

}  // namespace

std::vector<std::uint8_t> EncodePackage(PackageType type, std::span<const std::uint8_t> payload) {
  const std::size_t size = kHeaderSize + payload.size();
  GRASPD_CHECK_MSG(size <= kMaxPackageSize, "RTDE package larger than 65535 bytes");
  std::vector<std::uint8_t> out;
  out.reserve(size);
  out.push_back(static_cast<std::uint8_t>(size >> 8));
  out.push_back(static_cast<std::uint8_t>(size & 0xFF));
  out.push_back(static_cast<std::uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void PackageParser::Feed(std::span<const std::uint8_t> bytes) {
  // Compact once the consumed prefix dominates, so the buffer stays small on a
  // long-lived stream without moving bytes on every package.
  if (read_ > 0 && read_ * 2 >= buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(read_));
    read_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

Result<std::optional<Package>> PackageParser::Next() {
  if (buffered() < kHeaderSize) return std::optional<Package>{};
  const std::uint8_t* head = buffer_.data() + read_;
  const std::size_t size = (static_cast<std::size_t>(head[0]) << 8) | head[1];
  if (size < kHeaderSize) {
    return InvalidArgument(
        "size", "RTDE package size " + std::to_string(size) + " is smaller than its 3-byte header");
  }
  if (buffered() < size) return std::optional<Package>{};
  Package package;
  package.type = static_cast<PackageType>(head[2]);
  package.payload.assign(head + kHeaderSize, head + size);
  read_ += size;
  if (read_ == buffer_.size()) {
    buffer_.clear();
    read_ = 0;
  }
  return std::optional<Package>(std::move(package));
}

void PayloadWriter::U16(std::uint16_t v) {
  U8(static_cast<std::uint8_t>(v >> 8));
  U8(static_cast<std::uint8_t>(v));
}
void PayloadWriter::U32(std::uint32_t v) {
  U16(static_cast<std::uint16_t>(v >> 16));
  U16(static_cast<std::uint16_t>(v));
}
void PayloadWriter::U64(std::uint64_t v) {
  U32(static_cast<std::uint32_t>(v >> 32));
  U32(static_cast<std::uint32_t>(v));
}
void PayloadWriter::Double(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
void PayloadWriter::Text(std::string_view text) {
  bytes_.insert(bytes_.end(), text.begin(), text.end());
}

bool PayloadReader::U8(std::uint8_t* v) {
  if (remaining() < 1) return false;
  *v = bytes_[pos_++];
  return true;
}
bool PayloadReader::U16(std::uint16_t* v) {
  if (remaining() < 2) return false;
  *v = static_cast<std::uint16_t>((bytes_[pos_] << 8) | bytes_[pos_ + 1]);
  pos_ += 2;
  return true;
}
bool PayloadReader::U32(std::uint32_t* v) {
  if (remaining() < 4) return false;
  std::uint32_t r = 0;
  for (int i = 0; i < 4; ++i) r = (r << 8) | bytes_[pos_ + i];
  *v = r;
  pos_ += 4;
  return true;
}
bool PayloadReader::U64(std::uint64_t* v) {
  if (remaining() < 8) return false;
  std::uint64_t r = 0;
  for (int i = 0; i < 8; ++i) r = (r << 8) | bytes_[pos_ + i];
  *v = r;
  pos_ += 8;
  return true;
}
bool PayloadReader::I32(std::int32_t* v) {
  std::uint32_t u = 0;
  if (!U32(&u)) return false;
  *v = static_cast<std::int32_t>(u);
  return true;
}
bool PayloadReader::Double(double* v) {
  std::uint64_t u = 0;
  if (!U64(&u)) return false;
  *v = std::bit_cast<double>(u);
  return true;
}
bool PayloadReader::Text(std::size_t n, std::string* text) {
  if (remaining() < n) return false;
  text->assign(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
  pos_ += n;
  return true;
}
std::string PayloadReader::Rest() {
  std::string text;
  Text(remaining(), &text);
  return text;
}

std::string ControllerVersion::ToString() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) + "." +
         std::to_string(build);
}

std::vector<std::uint8_t> EncodeProtocolVersionRequest(std::uint16_t version) {
  PayloadWriter w;
  w.U16(version);
  return w.Take();
}

Result<std::uint16_t> DecodeProtocolVersionRequest(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  std::uint16_t version = 0;
  if (!r.U16(&version)) return Malformed("request_protocol_version", "needs a uint16 version");
  return version;
}

std::vector<std::uint8_t> EncodeAccepted(bool accepted) {
  return {accepted ? std::uint8_t{1} : std::uint8_t{0}};
}

Result<bool> DecodeAccepted(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  std::uint8_t accepted = 0;
  if (!r.U8(&accepted)) return Malformed("accepted", "reply needs a uint8 accepted flag");
  return accepted != 0;
}

std::vector<std::uint8_t> EncodeControllerVersion(const ControllerVersion& version) {
  PayloadWriter w;
  w.U32(version.major);
  w.U32(version.minor);
  w.U32(version.bugfix);
  w.U32(version.build);
  return w.Take();
}

Result<ControllerVersion> DecodeControllerVersion(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  ControllerVersion v;
  if (!r.U32(&v.major) || !r.U32(&v.minor) || !r.U32(&v.bugfix) || !r.U32(&v.build)) {
    return Malformed("get_urcontrol_version", "reply needs four uint32 (major minor bugfix build)");
  }
  return v;
}

std::vector<std::uint8_t> EncodeTextMessage(const TextMessage& text) {
  PayloadWriter w;
  const std::string_view message = std::string_view(text.message).substr(0, 255);
  const std::string_view source = std::string_view(text.source).substr(0, 255);
  w.U8(static_cast<std::uint8_t>(message.size()));
  w.Text(message);
  w.U8(static_cast<std::uint8_t>(source.size()));
  w.Text(source);
  w.U8(static_cast<std::uint8_t>(text.level));
  return w.Take();
}

Result<TextMessage> DecodeTextMessage(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  TextMessage text;
  std::uint8_t n = 0, level = 0;
  if (!r.U8(&n) || !r.Text(n, &text.message) || !r.U8(&n) || !r.Text(n, &text.source) ||
      !r.U8(&level)) {
    return Malformed("text_message", "truncated text message");
  }
  if (level > static_cast<std::uint8_t>(TextLevel::kInfo)) {
    return Malformed("text_message", "warning level " + std::to_string(level) + " is not 0..3");
  }
  text.level = static_cast<TextLevel>(level);
  return text;
}

std::vector<std::uint8_t> EncodeOutputSetupRequest(const OutputSetupRequest& request) {
  PayloadWriter w;
  w.Double(request.frequency_hz);
  w.Text(JoinNames(request.names));
  return w.Take();
}

Result<OutputSetupRequest> DecodeOutputSetupRequest(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  OutputSetupRequest request;
  if (!r.Double(&request.frequency_hz)) {
    return Malformed("setup_outputs", "request needs a double frequency");
  }
  request.names = SplitNames(r.Rest());
  return request;
}

std::vector<std::uint8_t> EncodeInputSetupRequest(const std::vector<std::string>& names) {
  PayloadWriter w;
  w.Text(JoinNames(names));
  return w.Take();
}

std::vector<std::string> DecodeInputSetupRequest(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  return SplitNames(r.Rest());
}

std::vector<std::uint8_t> EncodeSetupReply(const SetupReply& reply) {
  PayloadWriter w;
  w.U8(reply.recipe_id);
  w.Text(JoinNames(reply.types));
  return w.Take();
}

Result<SetupReply> DecodeSetupReply(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  SetupReply reply;
  if (!r.U8(&reply.recipe_id)) return Malformed("setup_reply", "reply needs a uint8 recipe id");
  reply.types = SplitNames(r.Rest());
  return reply;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ',';
    text += names[i];
  }
  return text;
}

std::vector<std::string> SplitNames(std::string_view text) {
  std::vector<std::string> names;
  if (text.empty()) return names;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    names.emplace_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return names;
}

}  // namespace graspd::ur::rtde
