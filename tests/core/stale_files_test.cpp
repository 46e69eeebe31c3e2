#include "core/stale_files.h"

#include <gtest/gtest.h>

#include <unistd.h>

namespace parkrl {
namespace {

TEST(StaleFiles, ThePidIsReadOnlyFromTheNamesForm) {
  EXPECT_EQ(pid_in_name(".out.tmp-123", ".out.tmp-", {""}), 123);
  EXPECT_EQ(pid_in_name(".out.tmp-123.old", ".out.tmp-", {"", ".old"}), 123);
  EXPECT_EQ(pid_in_name(".out.tmp-123.old", ".out.tmp-", {""}), std::nullopt);
  EXPECT_EQ(pid_in_name(".out.tmp-", ".out.tmp-", {""}), std::nullopt);
  EXPECT_EQ(pid_in_name(".out.tmp-12x", ".out.tmp-", {""}), std::nullopt);
  EXPECT_EQ(pid_in_name(".other.tmp-12", ".out.tmp-", {""}), std::nullopt);
  // More digits than a pid_t holds: not a name parkrl writes, and no overflow.
  EXPECT_EQ(pid_in_name(".out.tmp-123456789012345678901234567890", ".out.tmp-", {""}), std::nullopt);
}

TEST(StaleFiles, ThisProcessIsNotDead) {
  EXPECT_FALSE(left_by_dead_process(::getpid()));
  EXPECT_FALSE(left_by_dead_process(1));  // init: alive
  pid_t dead = 999999;
  while (!left_by_dead_process(dead)) ++dead;
  EXPECT_TRUE(left_by_dead_process(dead));
}

}  // namespace
}  // namespace parkrl
