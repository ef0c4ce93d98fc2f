#include "mesh/CoincidentPoints.h"

#include <gtest/gtest.h>

using namespace metricalign;

namespace
{
// Two unit tets sharing face (1,2,3) but each with its own copy of that face's points.
TetMesh twoTetsWithCopiedFace()
{
  TetMesh m;
  m.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0),
    Vec3(0, 0, 1), Vec3(1, 1, 1) };
  m.tets = { { { 0, 1, 2, 3 } }, { { 7, 4, 6, 5 } } };
  return m;
}
} // namespace

TEST(CoincidentPoints, CopiesMapToTheSmallestId)
{
  TetMesh m = twoTetsWithCopiedFace();
  const WeldResult r = weldCoincidentPoints(m, 0.0);
  EXPECT_EQ(r.weldedPoints, 3u);
  EXPECT_EQ(r.droppedTets, 0u);
  EXPECT_EQ(r.canonical[4], 1);
  EXPECT_EQ(r.canonical[5], 2);
  EXPECT_EQ(r.canonical[6], 3);
  EXPECT_EQ(r.canonical[7], 7);
  EXPECT_EQ(m.tets[1], (std::array<int, 4>{ { 7, 1, 3, 2 } }));
}

TEST(CoincidentPoints, ToleranceDecidesWhatIsCoincident)
{
  std::vector<Vec3> p = { Vec3(0, 0, 0), Vec3(1e-9, 0, 0), Vec3(3e-9, 0, 0), Vec3(1, 0, 0) };
  const WeldResult exact = findCoincidentPoints(p, 0.0);
  EXPECT_EQ(exact.weldedPoints, 0u);
  // 0 ~ 1e-9 ~ 3e-9 chain transitively at tolerance 2e-9; the far point stays.
  const WeldResult loose = findCoincidentPoints(p, 2e-9);
  EXPECT_EQ(loose.weldedPoints, 2u);
  EXPECT_EQ(loose.canonical[2], 0);
  EXPECT_EQ(loose.canonical[3], 3);
}

TEST(CoincidentPoints, CollapsedTetsAreDroppedAndReported)
{
  TetMesh m;
  m.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, 0, 0) };
  m.tets = { { { 0, 1, 2, 3 } }, { { 4, 1, 2, 0 } } };
  std::vector<std::size_t> kept;
  const WeldResult r = weldCoincidentPoints(m, 0.0, &kept);
  EXPECT_EQ(r.droppedTets, 1u);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(kept, (std::vector<std::size_t>{ 0 }));
}

TEST(CoincidentPoints, NonFinitePointsAreLeftAlone)
{
  std::vector<Vec3> p = { Vec3(0, 0, 0), Vec3(std::nan(""), 0, 0), Vec3(0, 0, 0) };
  const WeldResult r = findCoincidentPoints(p, 1e-12);
  EXPECT_EQ(r.canonical[1], 1);
  EXPECT_EQ(r.canonical[2], 0);
}

TEST(CoincidentPoints, RelativeToleranceScalesWithTheBox)
{
  std::vector<Vec3> p = { Vec3(0, 0, 0), Vec3(3, 4, 0) };
  EXPECT_DOUBLE_EQ(relativeWeldTolerance(p, 1e-10), 5e-10);
  EXPECT_EQ(relativeWeldTolerance({}, 1e-10), 0.0);
}
