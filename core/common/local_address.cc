#include "core/common/local_address.h"

#include <algorithm>
#include <array>

namespace graspd {
namespace {

bool StartsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

bool IsLoopbackIpv4(std::string_view host) {
  // 127.0.0.0/8, dotted quad only (a name like "127.example.com" is not loopback).
  if (!StartsWith(host, "127.")) return false;
  int dots = 0;
  for (char c : host) {
    if (c == '.') {
      ++dots;
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return dots == 3;
}

// The host of "host:port", "[v6]:port" or a bare host.
std::string_view HostOf(std::string_view address) {
  if (StartsWith(address, "[")) {
    const std::size_t close = address.find(']');
    return close == std::string_view::npos ? address : address.substr(1, close - 1);
  }
  const std::size_t colon = address.rfind(':');
  if (colon != std::string_view::npos && address.find(':') == colon) {
    return address.substr(0, colon);
  }
  return address;  // no port, or a bare IPv6 address
}

}  // namespace

bool IsLocalAddress(std::string_view address) {
  if (StartsWith(address, "unix:") || StartsWith(address, "unix-abstract:")) return true;
  // "dns:///host:port" or "dns://authority/host:port".
  if (StartsWith(address, "dns:")) {
    address.remove_prefix(4);
    if (StartsWith(address, "//")) {
      const std::size_t slash = address.find('/', 2);
      if (slash == std::string_view::npos) return false;
      address.remove_prefix(slash + 1);
    }
  } else if (StartsWith(address, "ipv4:") || StartsWith(address, "ipv6:")) {
    address.remove_prefix(5);
    // A list of addresses is local only when every one is.
    if (address.find(',') != std::string_view::npos) {
      std::size_t start = 0;
      while (start <= address.size()) {
        const std::size_t comma = std::min(address.find(',', start), address.size());
        if (!IsLocalAddress(address.substr(start, comma - start))) return false;
        start = comma + 1;
      }
      return true;
    }
  }
  const std::string_view host = HostOf(address);
  if (host == "localhost" || host == "::1" || host == "0:0:0:0:0:0:0:1") return true;
  return IsLoopbackIpv4(host);
}

}  // namespace graspd
