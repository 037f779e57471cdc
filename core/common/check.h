#pragma once
// Always-on invariant checks. A failed check is a bug in graspd, never bad
// input: it prints where and why, then aborts. Bad input is reported through
// graspd::Error (core/common/result.h) instead.

#include <cstdio>
#include <cstdlib>

namespace graspd::internal {
[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line,
                                     const char* message) {
  std::fprintf(stderr, "graspd: check failed at %s:%d: %s%s%s\n", file, line, condition,
               message[0] ? " — " : "", message);
  std::fflush(stderr);
  std::abort();
}
}  // namespace graspd::internal

#define GRASPD_CHECK(condition)                                            \
  do {                                                                     \
    if (!(condition)) {                                                    \
      ::graspd::internal::CheckFailed(#condition, __FILE__, __LINE__, ""); \
    }                                                                      \
  } while (false)

#define GRASPD_CHECK_MSG(condition, message)                                      \
  do {                                                                            \
    if (!(condition)) {                                                           \
      ::graspd::internal::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                             \
  } while (false)
