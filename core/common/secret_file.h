#pragma once
// Permission check for files that hold secrets (bearer tokens, TLS private
// keys): a file that other users of the machine can read is refused at
// start-up instead of being used. Refused: any permission bit for others, and
// group bits on a file the user owns. Allowed: group read on a file owned by
// root (uid 0) that the group cannot write — how Kubernetes mounts a Secret for
// a non-root pod with fsGroup (root:fsGroup, 0440), where the group is the pod
// itself (docs/security.md). Thread-safe (one stat call).

#include <optional>
#include <string>

namespace graspd {

// nullopt when `path` is private enough or cannot be stat'ed (the caller's
// read reports a missing file); else why, e.g. "'/etc/graspd/tokens.yaml' is
// readable by group or others (mode 0644); chmod 600 it".
std::optional<std::string> SecretFileProblem(const std::string& path);

}  // namespace graspd
