// OwnedFd: the descriptor it holds is closed exactly when its owner goes or takes another, and
// a move hands it over without closing it.
#include "drivers/io/owned_fd.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <cerrno>
#include <utility>

namespace lrodom::drivers::io {
namespace {

bool is_open(int fd) { return ::fcntl(fd, F_GETFD) != -1 || errno != EBADF; }

int new_socket() { return ::socket(AF_UNIX, SOCK_DGRAM, 0); }

TEST(OwnedFd, ClosesWhatItHoldsWhenItGoes) {
  const int fd = new_socket();
  ASSERT_GE(fd, 0);
  {
    const OwnedFd owner(fd);
    EXPECT_TRUE(owner.valid());
    EXPECT_EQ(owner.get(), fd);
    EXPECT_TRUE(is_open(fd));
  }
  EXPECT_FALSE(is_open(fd));
}

TEST(OwnedFd, MoveHandsItOverOpen) {
  const int fd = new_socket();
  OwnedFd first(fd);
  OwnedFd second(std::move(first));
  EXPECT_FALSE(first.valid());  // NOLINT(bugprone-use-after-move): what a move leaves is the point
  EXPECT_EQ(second.get(), fd);
  EXPECT_TRUE(is_open(fd));
  const int other = new_socket();
  OwnedFd third(other);
  third = std::move(second);  // closes `other`, takes `fd`
  EXPECT_FALSE(is_open(other));
  EXPECT_EQ(third.get(), fd);
  EXPECT_TRUE(is_open(fd));
}

TEST(OwnedFd, ResetClosesTheOldOneAndHoldsTheNew) {
  const int a = new_socket();
  const int b = new_socket();
  OwnedFd owner(a);
  owner.reset(b);
  EXPECT_FALSE(is_open(a));
  EXPECT_TRUE(is_open(b));
  owner.reset();
  EXPECT_FALSE(is_open(b));
  EXPECT_FALSE(owner.valid());
  owner.reset();  // holding none: nothing to close
}

}  // namespace
}  // namespace lrodom::drivers::io
