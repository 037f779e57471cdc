#include "client/graspctl/progress_bar.h"

#include <cstdio>
#include <string>

namespace graspd::graspctl {
namespace {

int Percent(std::uint64_t done, std::uint64_t total) {
  return total == 0 ? 100 : static_cast<int>(done * 100 / total);
}

std::string Mib(std::uint64_t bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return s;
}

}  // namespace

void ProgressBar::Update(std::uint64_t done, std::uint64_t total) {
  if (!interactive_) return;
  const int percent = Percent(done, total);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  out_ << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << percent
       << "% " << Mib(done) << " / " << Mib(total) << std::flush;
}

void ProgressBar::Finish(std::uint64_t done, std::uint64_t total) {
  if (interactive_) {
    Update(done, total);
    out_ << "\n";
  } else {
    out_ << "uploaded " << Mib(done) << " of " << Mib(total) << " (" << Percent(done, total)
         << "%)\n";
  }
}

}  // namespace graspd::graspctl
