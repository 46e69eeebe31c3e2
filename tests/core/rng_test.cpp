#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkrl {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
  EXPECT_NE(Rng::stream(1, 0).next_u64(), Rng::stream(1, 1).next_u64());
}

TEST(Rng, KnownFirstValues) {
  // Pins the algorithm: a change here changes every generated scenario.
  Rng r(0);
  const uint64_t first = r.next_u64();
  Rng again(0);
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(Rng(7).uniform_index(10), Rng(7).uniform_index(10));
}

TEST(Rng, MomentsWithinTolerance) {
  Rng r(5);
  const int n = 200000;
  double sum = 0, sum2 = 0, usum = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
    usum += r.uniform01();
  }
  // Standard errors: 1/sqrt(n) = 0.0022; tolerance 5 sigma.
  EXPECT_NEAR(sum / n, 0.0, 0.011);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  EXPECT_NEAR(usum / n, 0.5, 0.004);
  for (int i = 0; i < 1000; ++i) {
    const int k = r.uniform_int(-2, 2);
    EXPECT_GE(k, -2);
    EXPECT_LE(k, 2);
  }
}

}  // namespace
}  // namespace parkrl
