#include "daemon/control/peer.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

namespace hoop::control_socket {
namespace {

constexpr uid_t kDaemonUid = 995;
constexpr gid_t kHoopGid = 990;

struct FakeGroups {
  std::vector<gid_t> groups;
  int* calls;
  std::vector<gid_t> operator()(uid_t, gid_t) const {
    ++*calls;
    return groups;
  }
};

AccessPolicy policy(std::vector<gid_t> supplementary, int* calls) {
  return AccessPolicy{kDaemonUid, kHoopGid, "hoop", FakeGroups{std::move(supplementary), calls}};
}

TEST(ControlPeer, RootTheDaemonAndTheGroupAreLetIn) {
  int calls = 0;
  const AccessPolicy p = policy({100, 27}, &calls);
  EXPECT_TRUE(authorised({1, 0, 0}, p));             // root
  EXPECT_TRUE(authorised({1, kDaemonUid, 500}, p));  // the daemon's own user
  EXPECT_TRUE(authorised({1, 1000, kHoopGid}, p));   // primary group
  EXPECT_EQ(calls, 0) << "these need no user-database lookup";
  EXPECT_FALSE(authorised({1, 1000, 1000}, p));  // neither
  EXPECT_EQ(calls, 1);
}

TEST(ControlPeer, SupplementaryMembershipCounts) {
  int calls = 0;
  EXPECT_TRUE(authorised({1, 1000, 1000}, policy({1000, 27, kHoopGid}, &calls)));
  EXPECT_FALSE(authorised({1, 1000, 1000}, policy({1000, 27}, &calls)));
  EXPECT_FALSE(authorised({1, 1000, 1000}, policy({}, &calls)));  // no passwd entry
}

TEST(ControlPeer, WithoutALookupOnlyPrimaryGroupCounts) {
  const AccessPolicy p{kDaemonUid, kHoopGid, "hoop", {}};
  EXPECT_TRUE(authorised({1, 1000, kHoopGid}, p));
  EXPECT_FALSE(authorised({1, 1000, 1000}, p));
}

TEST(ControlPeer, TheLookupGetsThePeersUidAndPrimaryGid) {
  uid_t seen_uid = 0;
  gid_t seen_gid = 0;
  const AccessPolicy p{kDaemonUid, kHoopGid, "hoop", [&](uid_t uid, gid_t gid) {
                         seen_uid = uid;
                         seen_gid = gid;
                         return std::vector<gid_t>{};
                       }};
  EXPECT_FALSE(authorised({42, 1234, 5678}, p));
  EXPECT_EQ(seen_uid, 1234u);
  EXPECT_EQ(seen_gid, 5678u);
}

TEST(ControlPeer, RefusalSaysHowToGetIn) {
  const AccessPolicy p{kDaemonUid, kHoopGid, "hoop", {}};
  EXPECT_EQ(refusal_message({1, 1000, 1000}, p, "alice"),
            "not authorised: uid 1000 is not in group hoop (sudo usermod -aG hoop alice)");
  EXPECT_EQ(refusal_message({1, 1000, 1000}, p, ""),
            "not authorised: uid 1000 is not in group hoop (sudo usermod -aG hoop USER)");
  const AccessPolicy unnamed{kDaemonUid, kHoopGid, "", {}};
  EXPECT_EQ(refusal_message({1, 1000, 1000}, unnamed, "bob"),
            "not authorised: uid 1000 is not in group 990 (sudo usermod -aG 990 bob)");
}

TEST(ControlPeer, ReadsTheKernelsCredentials) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  const auto peer = peer_credentials(fds[0]);
  ASSERT_TRUE(peer.ok()) << peer.error().message;
  EXPECT_EQ(peer->pid, ::getpid());
  EXPECT_EQ(peer->uid, ::geteuid());
  EXPECT_EQ(peer->gid, ::getegid());
  ::close(fds[0]);
  ::close(fds[1]);
  EXPECT_FALSE(peer_credentials(-1).ok());
}

TEST(ControlPeer, TheUserDatabaseKnowsThisProcess) {
  const auto groups = system_groups(::getuid(), ::getgid());
  if (user_name(::getuid()).empty()) GTEST_SKIP() << "this uid has no passwd entry";
  EXPECT_NE(std::find(groups.begin(), groups.end(), ::getgid()), groups.end());
  EXPECT_TRUE(system_groups(2'000'000'000u, 1).empty());  // no such user
}

}  // namespace
}  // namespace hoop::control_socket
