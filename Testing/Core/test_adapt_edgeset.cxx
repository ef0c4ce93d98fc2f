// Tests of the adapter's open-addressing edge set.
#include "adapt/BoundaryModel.h"
#include "adapt/EdgeSet.h"

#include <gtest/gtest.h>

#include <set>

using namespace metricalign;

TEST(EdgeSet, InsertReportsNewKeysOnceAndGrows)
{
  EdgeSet s;
  s.reset(4); // far too small: must grow
  std::set<std::uint64_t> reference;
  for (int a = 0; a < 300; ++a)
  {
    for (int b = a + 1; b < a + 40; ++b)
    {
      const std::uint64_t k = edgeKey(a, b);
      EXPECT_EQ(s.insert(k), reference.insert(k).second);
      EXPECT_FALSE(s.insert(edgeKey(b, a))); // undirected: same key
    }
  }
  EXPECT_EQ(s.size(), reference.size());
  EXPECT_EQ(s.size(), 300u * 39u);
  EXPECT_TRUE(s.contains(edgeKey(17, 50)));
  EXPECT_FALSE(s.contains(edgeKey(17, 57))); // b - a = 40 never inserted
  EXPECT_FALSE(s.contains(edgeKey(0, 0)));
}

TEST(EdgeSet, ResetEmptiesTheSet)
{
  EdgeSet s;
  s.reset(100);
  EXPECT_TRUE(s.insert(edgeKey(3, 4)));
  EXPECT_TRUE(s.contains(edgeKey(4, 3)));
  s.reset(100);
  EXPECT_EQ(s.size(), 0u);
  EXPECT_FALSE(s.contains(edgeKey(3, 4)));
  EXPECT_TRUE(s.insert(edgeKey(3, 4)));
  EXPECT_TRUE(s.insert(edgeKey(0, 1))); // key 1: a small key near the empty marker's neighbourhood
  EXPECT_EQ(s.size(), 2u);
}
