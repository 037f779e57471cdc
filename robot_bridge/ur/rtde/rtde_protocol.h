#pragma once
// Universal Robots RTDE wire format (protocol version 2), shared by the
// bridge's client and the simulator's server. A package is
//   uint16 size (big-endian, includes this 3-byte header) | uint8 type | payload
// and every number in a payload is big-endian. PackageParser frames a byte
// stream: packages split across reads and several merged in one read come out
// whole. The message codecs below encode and decode the payloads of the
// control messages; rtde_data.h covers the data packages' values.
// Thread safety: none (one parser per connection and reader thread).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace graspd::ur::rtde {

enum class PackageType : std::uint8_t {
  kRequestProtocolVersion = 'V',
  kGetUrControlVersion = 'v',
  kTextMessage = 'M',
  kDataPackage = 'U',
  kSetupOutputs = 'O',
  kSetupInputs = 'I',
  kStart = 'S',
  kPause = 'P',
};

inline constexpr std::uint16_t kProtocolVersion = 2;
inline constexpr std::size_t kHeaderSize = 3;
inline constexpr std::size_t kMaxPackageSize = 0xFFFF;  // the size field is a uint16
inline constexpr double kMaxFrequencyHz = 500;          // the e-Series control loop

struct Package {
  PackageType type{};
  std::vector<std::uint8_t> payload;
};

// Header + payload. GRASPD_CHECKs that the whole package fits in 65535 bytes.
std::vector<std::uint8_t> EncodePackage(PackageType type, std::span<const std::uint8_t> payload);

class PackageParser {
 public:
  void Feed(std::span<const std::uint8_t> bytes);
  // The next complete package, std::nullopt while more bytes are needed;
  // kInvalidArgument ("size") when a header announces fewer than 3 bytes (the
  // stream cannot be resynchronised: close the connection).
  Result<std::optional<Package>> Next();
  std::size_t buffered() const { return buffer_.size() - read_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t read_ = 0;  // consumed prefix, compacted lazily
};

// Big-endian payload builder.
class PayloadWriter {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U16(std::uint16_t v);
  void U32(std::uint32_t v);
  void U64(std::uint64_t v);
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void Double(double v);
  void Text(std::string_view text);  // raw bytes, no length
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Big-endian payload reader; each read returns false (and reads nothing) when
// too few bytes are left.
class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool U8(std::uint8_t* v);
  bool U16(std::uint16_t* v);
  bool U32(std::uint32_t* v);
  bool U64(std::uint64_t* v);
  bool I32(std::int32_t* v);
  bool Double(double* v);
  bool Text(std::size_t n, std::string* text);
  std::string Rest();  // everything left, as text
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

// --- Control message payloads (requests from the client, replies from the
// controller). Decoders return kInvalidArgument naming the message when the
// payload is short or malformed.

struct ControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
  std::string ToString() const;  // "5.11.1.108318"
};

// RTDE_TEXT_MESSAGE (v2): uint8 length + message, uint8 length + source,
// uint8 warning level.
enum class TextLevel : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
struct TextMessage {
  std::string message;
  std::string source;
  TextLevel level = TextLevel::kInfo;
};

// RTDE_CONTROL_PACKAGE_SETUP_OUTPUTS request (v2): double frequency + names.
struct OutputSetupRequest {
  double frequency_hz = 125;
  std::vector<std::string> names;
};

// Setup outputs / inputs reply: recipe id (0 = not set up) + one type name per
// requested variable ("DOUBLE", "VECTOR6D", ..., or "NOT_FOUND").
struct SetupReply {
  std::uint8_t recipe_id = 0;
  std::vector<std::string> types;
};

std::vector<std::uint8_t> EncodeProtocolVersionRequest(std::uint16_t version);
Result<std::uint16_t> DecodeProtocolVersionRequest(std::span<const std::uint8_t> payload);
// Replies of V, S and P: uint8 accepted.
std::vector<std::uint8_t> EncodeAccepted(bool accepted);
Result<bool> DecodeAccepted(std::span<const std::uint8_t> payload);

std::vector<std::uint8_t> EncodeControllerVersion(const ControllerVersion& version);
Result<ControllerVersion> DecodeControllerVersion(std::span<const std::uint8_t> payload);

std::vector<std::uint8_t> EncodeTextMessage(const TextMessage& text);
Result<TextMessage> DecodeTextMessage(std::span<const std::uint8_t> payload);

std::vector<std::uint8_t> EncodeOutputSetupRequest(const OutputSetupRequest& request);
Result<OutputSetupRequest> DecodeOutputSetupRequest(std::span<const std::uint8_t> payload);
// Setup inputs request: the comma-separated names only.
std::vector<std::uint8_t> EncodeInputSetupRequest(const std::vector<std::string>& names);
std::vector<std::string> DecodeInputSetupRequest(std::span<const std::uint8_t> payload);

std::vector<std::uint8_t> EncodeSetupReply(const SetupReply& reply);
Result<SetupReply> DecodeSetupReply(std::span<const std::uint8_t> payload);

// "a,b,c" <-> {"a","b","c"}; empty text gives no names.
std::string JoinNames(const std::vector<std::string>& names);
std::vector<std::string> SplitNames(std::string_view text);

}  // namespace graspd::ur::rtde
