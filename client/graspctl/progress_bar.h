#pragma once
// Upload progress on a stream: a redrawn bar when the stream is a terminal,
// otherwise nothing until Finish() prints one final line (logs stay clean).

#include <cstdint>
#include <ostream>

namespace graspd::graspctl {

class ProgressBar {
 public:
  ProgressBar(std::ostream& out, bool interactive) : out_(out), interactive_(interactive) {}
  void Update(std::uint64_t done_bytes, std::uint64_t total_bytes);
  void Finish(std::uint64_t done_bytes, std::uint64_t total_bytes);

 private:
  std::ostream& out_;
  bool interactive_;
  int last_percent_ = -1;
};

}  // namespace graspd::graspctl
