// The flight's integer time base: rates that divide the physics rate, events
// (camera, video) at rates that do not, and latencies in whole ticks.
#include <gtest/gtest.h>

#include <vector>

#include "rmpcatch/flight/clock.hpp"

using namespace rmpcatch::flight;

TEST(Clock, TicksPerSecondNeedsAWholeNumber) {
  EXPECT_EQ(ticksPerSecond(0.002), 500u);
  EXPECT_EQ(ticksPerSecond(0.001), 1000u);
  EXPECT_THROW(ticksPerSecond(0.003), std::invalid_argument);
  EXPECT_THROW(ticksPerSecond(0.0), std::invalid_argument);
}

TEST(Clock, PeriodTicksOnlyForRatesThatDivideThePhysicsRate) {
  EXPECT_EQ(periodTicks(10.0, 0.002, "r"), 50u);
  EXPECT_EQ(periodTicks(500.0, 0.002, "r"), 1u);
  EXPECT_EQ(periodTicksOrZero(30.0, 0.002), 0u);   // 16.67 ticks
  EXPECT_EQ(periodTicksOrZero(1000.0, 0.002), 0u); // faster than physics
  EXPECT_THROW(periodTicks(30.0, 0.002, "camera"), std::invalid_argument);
}

TEST(EventClock, FramesAt30HzOnA500HzClockAreOnTheFirstTickAtOrAfterKOver30) {
  EventClock c(30.0, 0.002);
  std::vector<std::uint64_t> ticks;
  for (std::uint64_t k = 0; k <= 500; ++k) {  // 1 s
    if (c.due(k)) {
      ticks.push_back(k);
      c.fired(k);
    }
  }
  ASSERT_EQ(ticks.size(), 31u);  // t = 0, 1/30, ..., 1
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    // tick = ceil(i * 500 / 30): 0, 17, 34, 50, 67, ...
    EXPECT_EQ(ticks[i], (i * 500 + 29) / 30) << i;
    EXPECT_GE(ticks[i] * 0.002, i / 30.0 - 1e-12);
    EXPECT_LT(ticks[i] * 0.002, i / 30.0 + 0.002);
  }
}

TEST(EventClock, NonIntegerRatesAreExactToTheTick) {
  EventClock c(29.97, 0.002);  // NTSC: event k at ceil(k * 500 / 29.97)
  EXPECT_EQ(c.tickOf(0), 0u);
  EXPECT_EQ(c.tickOf(2997), 50000u);  // exactly 100 s
  EXPECT_EQ(c.tickOf(1), 17u);        // 16.68 → 17
  EXPECT_EQ(c.lastIndexAt(16), 0u);
  EXPECT_EQ(c.lastIndexAt(17), 1u);
}

TEST(EventClock, AMissedEventStaysMissed) {
  EventClock c(30.0, 0.002);
  c.fired(100);  // event 6 is at tick 100; the next is 7 at tick 117
  EXPECT_EQ(c.nextTick(), 117u);
  c.fired(140);  // late (event 8 was at 134): next is event 9 at 150
  EXPECT_EQ(c.nextTick(), 150u);
}

TEST(Clock, LatencyIsRoundedUpToWholeTicks) {
  EXPECT_EQ(delayTicks(0.0, 0.002), 0u);
  EXPECT_EQ(delayTicks(0.05, 0.002), 25u);
  EXPECT_EQ(delayTicks(0.0501, 0.002), 26u);
  EXPECT_EQ(delayTicks(0.001, 0.002), 1u);
}
