// Tests of the adapter's work-queue bookkeeping: per-vertex / per-tet change clocks of
// MutableTetMesh and the changed-edge lists of the optimisation.
#include "test_adapt_meshes.h"

#include "adapt/MeshOptimization.h"
#include "adapt/MutableTetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace metricalign;

namespace
{
MutableTetMesh boxMesh(int n = 2)
{
  const testmesh::Mesh m = testmesh::box(n, n, n);
  MutableTetMesh mesh;
  EXPECT_TRUE(mesh.build(m.points, m.tets, nullptr));
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.neighbours[t][i] < 0)
      {
        mesh.faceTag[t][i] = 0; // the box surface, as the boundary model would tag it
      }
    }
  }
  return mesh;
}
} // namespace

TEST(AdaptWorkQueue, EverythingCountsAsChangedBeforeTheFirstSweep)
{
  MutableTetMesh mesh = boxMesh();
  std::vector<std::array<int, 2>> all, touched;
  mesh.edges(all);
  touchedEdges(mesh, 0, touched);
  EXPECT_EQ(touched, all);
  EXPECT_GT(all.size(), 0u);
  // Nothing changed since now: no edge is listed.
  touchedEdges(mesh, mesh.changeClock, touched);
  EXPECT_TRUE(touched.empty());
}

TEST(AdaptWorkQueue, ReplaceMarksExactlyTheVerticesAndTetsOfTheChange)
{
  MutableTetMesh mesh = boxMesh();
  const std::uint64_t mark = mesh.changeClock;
  // Split the first interior face by a 2-3 swap-like replacement: take a tet and its
  // neighbour across an untagged face, and re-insert them unchanged (same tets, new slots).
  int t = -1, i = -1;
  for (int s = 0; s < static_cast<int>(mesh.tets.size()) && t < 0; ++s)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (mesh.neighbours[s][k] >= 0)
      {
        t = s;
        i = k;
        break;
      }
    }
  }
  ASSERT_GE(t, 0);
  const int n = mesh.neighbours[t][i];
  std::set<int> changedVerts(mesh.tets[t].begin(), mesh.tets[t].end());
  changedVerts.insert(mesh.tets[n].begin(), mesh.tets[n].end());
  const std::vector<NewTet> added{ { mesh.tets[t], mesh.region[t] },
    { mesh.tets[n], mesh.region[n] } };
  ASSERT_TRUE(mesh.replace({ t, n }, added));
  std::string why;
  EXPECT_TRUE(mesh.checkConsistency(&why)) << why;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    EXPECT_EQ(mesh.changedSince(v, mark), changedVerts.count(v) == 1) << "vertex " << v;
  }
  int changedTets = 0;
  for (int s = 0; s < static_cast<int>(mesh.tets.size()); ++s)
  {
    changedTets += mesh.alive(s) && mesh.tetChangedSince(s, mark) ? 1 : 0;
  }
  EXPECT_EQ(changedTets, 2);
  // The listed edges are those with a changed end, and all of them.
  std::vector<std::array<int, 2>> all, touched;
  mesh.edges(all);
  touchedEdges(mesh, mark, touched);
  std::vector<std::array<int, 2>> expected;
  std::copy_if(all.begin(), all.end(), std::back_inserter(expected),
    [&](const std::array<int, 2>& e)
    { return changedVerts.count(e[0]) || changedVerts.count(e[1]); });
  EXPECT_EQ(touched, expected);
  EXPECT_LT(touched.size(), all.size());
}

TEST(AdaptWorkQueue, TouchTetsMarksTheBallOfAMovedVertex)
{
  MutableTetMesh mesh = boxMesh(3);
  const std::uint64_t mark = mesh.changeClock;
  const int centre = 1 + 4 * (1 + 4 * 1); // grid point (1, 1, 1) of the 4x4x4 points
  std::vector<int> ballV, nbrs;
  mesh.ball(centre, ballV);
  mesh.neighboursFromBall(centre, ballV, nbrs);
  ASSERT_FALSE(ballV.empty());
  mesh.touchTets(ballV);
  EXPECT_TRUE(mesh.changedSince(centre, mark));
  for (int v : nbrs)
  {
    EXPECT_TRUE(mesh.changedSince(v, mark));
  }
  for (int t : ballV)
  {
    EXPECT_TRUE(mesh.tetChangedSince(t, mark));
  }
  // Grid point (3, 3, 3) is two cells away: not in any tet of the ball.
  const int far = 63;
  EXPECT_EQ(std::count(nbrs.begin(), nbrs.end(), far), 0);
  EXPECT_FALSE(mesh.changedSince(far, mark));
}
