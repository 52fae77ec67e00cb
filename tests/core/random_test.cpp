#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teletwin {
namespace {

TEST(Rng, StreamsAreReproducibleAndIndependent) {
  Rng a(1, "x"), b(1, "x"), c(1, "y"), d(2, "x");
  for (int i = 0; i < 100; ++i) {
    const uint64_t va = a.Next();
    EXPECT_EQ(va, b.Next());
    EXPECT_NE(va, c.Next());
    EXPECT_NE(va, d.Next());
  }
}

TEST(Rng, NormalMoments) {
  Rng r(123, "moments");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(2.0, 3.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // standard errors: mean 3/sqrt(n) = 0.0067, variance ~ 9 sqrt(2/n) = 0.028; 5 sigma
  EXPECT_NEAR(mean, 2.0, 0.034);
  EXPECT_NEAR(var, 9.0, 0.15);
}

TEST(Rng, UniformRange) {
  Rng r(5);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform(-2, 3);
    ASSERT_GE(u, -2);
    ASSERT_LT(u, 3);
  }
}

}  // namespace
}  // namespace teletwin
