#include "core/common/secret_file.h"

#include <sys/stat.h>

#include <cstdio>

namespace graspd {

std::optional<std::string> SecretFileProblem(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  const mode_t mode = info.st_mode & 07777;
  const bool others = (mode & S_IRWXO) != 0;
  const bool group = (mode & S_IRWXG) != 0;
  const bool root_owned_group_read = info.st_uid == 0 && (mode & (S_IWGRP | S_IXGRP)) == 0;
  if (!others && (!group || root_owned_group_read)) return std::nullopt;
  char octal[8];
  std::snprintf(octal, sizeof octal, "%04o", static_cast<unsigned>(mode));
  return "'" + path + "' is open to group or others (mode " + octal + "); chmod 600 it";
}

}  // namespace graspd
