#pragma once
// Whether a gRPC address stays on this machine: a unix socket ("unix:",
// "unix-abstract:") or a loopback host (localhost, 127.0.0.0/8, ::1), with an
// optional "dns:///", "ipv4:" or "ipv6:" scheme. Used to refuse robot control
// and bearer tokens on plaintext network ports (docs/security.md): anything
// else, "0.0.0.0" / "[::]" included, counts as reachable from the network.
// Pure function; thread-safe.

#include <string_view>

namespace graspd {

// `address`: a listen address (host:port) or a client target.
bool IsLocalAddress(std::string_view address);

}  // namespace graspd
