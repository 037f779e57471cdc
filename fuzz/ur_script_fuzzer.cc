// Bytes as URScript text arriving on the simulated controller's secondary
// interface, split into programs and commands by UrScriptCollector as the
// simulator does. The first byte picks the read size. Invariants: the scripts
// do not depend on how the text was split into reads, and each ends in '\n'.
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/check.h"
#include "robot_bridge/sim/controller/primary_interface_server.h"

namespace {

// Every script of `text` read in pieces of `read_size`; false after the
// collector refused the text (more than 1 MiB pending).
bool Collect(std::string_view text, std::size_t read_size, std::vector<std::string>* scripts) {
  graspd::ur::UrScriptCollector collector;
  for (std::size_t at = 0; at < text.size(); at += read_size) {
    graspd::Result<std::vector<std::string>> more =
        collector.Append(text.substr(at, std::min(read_size, text.size() - at)));
    if (!more.ok()) return false;
    scripts->insert(scripts->end(), more->begin(), more->end());
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t read_size = 1 + data[0] % 32;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::vector<std::string> whole, pieces;
  const bool whole_ok = Collect(text, text.size() + 1, &whole);
  const bool pieces_ok = Collect(text, read_size, &pieces);
  GRASPD_CHECK(whole_ok == pieces_ok);
  if (!whole_ok) return 0;
  GRASPD_CHECK(whole == pieces);
  for (const std::string& script : whole) GRASPD_CHECK(!script.empty() && script.back() == '\n');
  return 0;
}
