#include "common/ApproximateCount.h"

#include <gtest/gtest.h>

#include <limits>

using metricalign::approximateCount;

TEST(ApproximateCount, IsAnIntegerBelowTenToTheFifteenth)
{
  EXPECT_EQ(approximateCount(12345.4), "12345");
  EXPECT_EQ(approximateCount(8485281.4), "8485281");
  EXPECT_EQ(approximateCount(0.0), "0");
}

TEST(ApproximateCount, IsScientificAboveItAndNeverOverflows)
{
  EXPECT_EQ(approximateCount(3.4e19), "3.4e+19");
  EXPECT_EQ(approximateCount(8.49e21), "8.5e+21");
  EXPECT_EQ(approximateCount(std::numeric_limits<double>::infinity()), "an unbounded number of");
  EXPECT_EQ(approximateCount(std::numeric_limits<double>::quiet_NaN()), "an unbounded number of");
}
