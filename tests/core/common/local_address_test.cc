// Which addresses count as "this machine only" for robot control and tokens
// over plaintext: loopback and unix sockets, never a wildcard or a name.
#include "core/common/local_address.h"

#include <gtest/gtest.h>

namespace graspd {
namespace {

TEST(LocalAddressTest, LoopbackAndUnixAreLocal) {
  for (const char* address : {"127.0.0.1:50051", "127.0.0.1:0", "127.1.2.3:9", "localhost:50051",
                              "[::1]:50051", "unix:/run/graspd.sock", "unix-abstract:graspd",
                              "dns:///localhost:50051", "dns://8.8.8.8/127.0.0.1:1",
                              "ipv4:127.0.0.1:5,127.0.0.2:6", "ipv6:[::1]:50051", "localhost"}) {
    EXPECT_TRUE(IsLocalAddress(address)) << address;
  }
}

TEST(LocalAddressTest, WildcardsNamesAndOtherHostsAreNot) {
  for (const char* address : {"0.0.0.0:50051", "0.0.0.0:0", "[::]:50051", ":50051", "graspd:50051",
                              "10.0.0.7:50051", "127.example.com:1", "127.0.0.1.example.com:1",
                              "dns:///graspd-headless.graspd.svc.cluster.local:50051",
                              "ipv4:127.0.0.1:5,10.0.0.1:6", "[fe80::1]:50051", ""}) {
    EXPECT_FALSE(IsLocalAddress(address)) << address;
  }
}

}  // namespace
}  // namespace graspd
