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

// A lattice (points share planes and lines) with shifted copies of some of its points, in
// shuffled order: every copy maps to the smallest id among the lattice point and its copies,
// as a brute-force union of all pairs within the tolerance says.
TEST(CoincidentPoints, LatticeCopiesMatchBruteForce)
{
  const double h = 0.1, tolerance = 1e-6;
  std::vector<Vec3> p;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 9; ++k)
        p.emplace_back(i * h, j * h, k * h);
  const std::size_t lattice = p.size();
  for (std::size_t c = 0; c < lattice; c += 7)
  {
    // Copies within the tolerance on every axis (one of them just inside it on x), and one
    // outside it.
    p.push_back(p[c] + Vec3(0.999 * tolerance, -0.5 * tolerance, 0.25 * tolerance));
    p.push_back(p[c] + Vec3(-0.3 * tolerance, 0.0, -0.9 * tolerance));
    p.push_back(p[c] + Vec3(0.0, 0.0, 3.0 * tolerance));
  }
  std::vector<int> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>((i * 7919) % order.size()); // 7919 is prime to the size
  std::vector<Vec3> shuffled(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    shuffled[static_cast<std::size_t>(order[i])] = p[i];

  std::vector<int> expected(shuffled.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    expected[i] = static_cast<int>(i);
  bool changed = true;
  while (changed) // min-label propagation over all coincident pairs: the group's smallest id
  {
    changed = false;
    for (std::size_t a = 0; a < shuffled.size(); ++a)
      for (std::size_t b = a + 1; b < shuffled.size(); ++b)
        if ((shuffled[a] - shuffled[b]).cwiseAbs().maxCoeff() <= tolerance && expected[a] != expected[b])
        {
          expected[a] = expected[b] = std::min(expected[a], expected[b]);
          changed = true;
        }
  }
  const WeldResult r = findCoincidentPoints(shuffled, tolerance);
  EXPECT_EQ(r.canonical, expected);
  std::size_t welded = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    welded += expected[i] != static_cast<int>(i) ? 1 : 0;
  EXPECT_EQ(r.weldedPoints, welded);
  EXPECT_EQ(welded, 2 * ((lattice + 6) / 7)); // the two near copies of each sampled point
}
