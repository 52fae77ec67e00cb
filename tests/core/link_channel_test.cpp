#include "core/link_channel.h"

#include <gtest/gtest.h>

namespace teletwin {
namespace {

TEST(LinkChannel, ConstantDelay) {
  LinkChannel<int> link({0.05, 0, 0, 0}, 1, "test");
  link.Send(0.0, 1);
  link.Send(0.01, 2);
  int m = 0;
  EXPECT_FALSE(link.Receive(0.049, m));
  ASSERT_TRUE(link.Receive(0.05, m));
  EXPECT_EQ(m, 1);
  EXPECT_FALSE(link.Receive(0.059, m));
  ASSERT_TRUE(link.Receive(0.0600001, m));
  EXPECT_EQ(m, 2);
}

TEST(LinkChannel, JitterKeepsOrderAndBounds) {
  LinkChannel<int> link({0.02, 0.03, 0, 0}, 9, "test");
  for (int i = 0; i < 1000; ++i) link.Send(i * 0.001, i);
  int expected = 0;
  for (double t = 0; t < 2.0; t += 0.0005) {
    int m = 0;
    while (link.Receive(t, m)) {
      EXPECT_EQ(m, expected);
      // arrival no earlier than send + delay, no later than send + delay + jitter (+ the order wait)
      EXPECT_GE(t + 1e-12, expected * 0.001 + 0.02);
      ++expected;
    }
  }
  EXPECT_EQ(expected, 1000);
}

TEST(LinkChannel, LossRateMatchesProbability) {
  LinkChannel<int> link({0, 0, 0.2, 0}, 3, "test");
  for (int i = 0; i < 20000; ++i) link.Send(0, i);
  // binomial: sd = sqrt(n p (1-p)) = 56.6; 5 sd
  EXPECT_NEAR(static_cast<double>(link.Lost()), 4000.0, 5 * 56.6);
}

TEST(LinkChannel, SameSeedSameStream) {
  LinkChannel<int> a({0.01, 0.02, 0.1, 0}, 5, "s"), b({0.01, 0.02, 0.1, 0}, 5, "s"), c({0.01, 0.02, 0.1, 0}, 6, "s");
  std::vector<bool> ra, rb, rc;
  for (int i = 0; i < 200; ++i) {
    ra.push_back(a.Send(i * 0.001, i));
    rb.push_back(b.Send(i * 0.001, i));
    rc.push_back(c.Send(i * 0.001, i));
  }
  EXPECT_EQ(ra, rb);
  EXPECT_NE(ra, rc);
}

TEST(LinkChannel, RingGrowsPastItsCapacityKeepingOrder) {
  LinkChannel<int> link({1.0, 0, 0, 0}, 1, "ring", 4);  // 4 slots, 10 in flight
  for (int i = 0; i < 10; ++i) link.Send(i * 0.01, i);
  EXPECT_EQ(link.InFlight(), 10u);
  int m = -1, got = 0;
  while (link.Receive(5.0, m)) EXPECT_EQ(m, got++);
  EXPECT_EQ(got, 10);
  // the latest of several arrivals
  for (int i = 0; i < 5; ++i) link.Send(6 + i * 0.01, 100 + i);
  ASSERT_TRUE(link.ReceiveLatest(8.0, m));
  EXPECT_EQ(m, 104);
  EXPECT_EQ(link.InFlight(), 0u);
}

TEST(LinkChannel, RejectsBadSettings) {
  EXPECT_THROW((LinkChannel<int>({-1, 0, 0, 0}, 1, "x")), std::invalid_argument);
  EXPECT_THROW((LinkChannel<int>({0, 0, 1.0, 0}, 1, "x")), std::invalid_argument);
}

}  // namespace
}  // namespace teletwin
