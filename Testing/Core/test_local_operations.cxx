// Tests of the optimiser's local operations: edge collapses (EdgeCollapse.h), smoothing rules
// (Smoothing.h).
#include "test_adapt_meshes.h"

#include "adapt/AdaptContext.h"
#include "adapt/BoundaryModel.h"
#include "adapt/CavityInsertion.h"
#include "adapt/EdgeCollapse.h"
#include "adapt/EdgeSplit.h"
#include "adapt/LatticeWallTraces.h"
#include "adapt/LocalReconnection.h"
#include "adapt/MeshOptimization.h"
#include "adapt/Smoothing.h"
#include "adapt/SpatialOrder.h"
#include "adapt/WorstTetRepair.h"
#include "metric/AnalyticMetric.h"

#include <gtest/gtest.h>

using namespace metricalign;

namespace
{
/// A 4^3 box with its boundary model and a uniform metric, ready for local operations.
struct BoxFixture
{
  testmesh::Mesh box = testmesh::box(4, 4, 4);
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AnalyticMetric metric{ AnalyticMetricKind::Uniform, 0.25, 0.25 };
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, metric, options, stats, progress };

  BoxFixture()
  {
    EXPECT_TRUE(mesh.build(box.points, box.tets, nullptr));
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
    {
      mesh.setMetric(static_cast<int>(v), metric.at(mesh.points[v]));
    }
    boundary.build(mesh, 30.0, nullptr, nullptr);
  }

  /// An edge of the grid between two interior vertices.
  std::array<int, 2> interiorEdge()
  {
    std::vector<std::array<int, 2>> edges;
    mesh.edges(edges);
    for (const auto& e : edges)
    {
      if (mesh.kind[e[0]] == VertexKind::Interior && mesh.kind[e[1]] == VertexKind::Interior)
      {
        return e;
      }
    }
    ADD_FAILURE() << "no interior edge";
    return { { -1, -1 } };
  }

  void expectValid()
  {
    std::vector<Vec3> points;
    std::vector<std::array<int, 4>> tets;
    std::vector<int> remap(mesh.points.size(), -1);
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
    {
      if (mesh.vertexTet[v] >= 0)
      {
        remap[v] = static_cast<int>(points.size());
        points.push_back(mesh.points[v]);
      }
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    {
      if (mesh.alive(static_cast<int>(t)))
      {
        const auto& v = mesh.tets[t];
        tets.push_back({ { remap[v[0]], remap[v[1]], remap[v[2]], remap[v[3]] } });
      }
    }
    const testmesh::Validity validity = testmesh::checkValidity(points, tets);
    EXPECT_EQ(validity.nonPositive, 0u);
    EXPECT_EQ(validity.nonManifold, 0u);
    EXPECT_NEAR(validity.volume, 1.0, 1e-12);
  }
};
} // namespace

TEST(EdgeCollapse, MidpointCollapseMergesBothEndsHalfway)
{
  BoxFixture f;
  const auto [a, b] = f.interiorEdge();
  const Vec3 midpoint = 0.5 * (f.mesh.points[a] + f.mesh.points[b]); // uniform metric
  const std::size_t tetsBefore = f.mesh.liveTetCount();
  ASSERT_TRUE(collapseEdgeAtMidpoint(f.ctx, a, b, 0.0, 1e300));
  EXPECT_LT(f.mesh.vertexTet[a], 0) << "a is removed";
  EXPECT_GE(f.mesh.vertexTet[b], 0);
  EXPECT_LT((f.mesh.points[b] - midpoint).norm(), 1e-12);
  EXPECT_LT(f.mesh.liveTetCount(), tetsBefore);
  f.expectValid();
}

TEST(EdgeCollapse, RefusedMidpointCollapseLeavesTheMeshUntouched)
{
  BoxFixture f;
  const auto [a, b] = f.interiorEdge();
  const Vec3 pa = f.mesh.points[a], pb = f.mesh.points[b];
  const Metric mb = f.mesh.metrics[b];
  const std::size_t tetsBefore = f.mesh.liveTetCount();
  // No tet of the merged ball can be nearly regular on a Kuhn-split grid.
  EXPECT_FALSE(collapseEdgeAtMidpoint(f.ctx, a, b, 0.99, 1e300));
  EXPECT_EQ(f.mesh.points[a], pa);
  EXPECT_EQ(f.mesh.points[b], pb);
  EXPECT_EQ(f.mesh.metrics[b].m, mb.m);
  EXPECT_EQ(f.mesh.liveTetCount(), tetsBefore);
  f.expectValid();
}

namespace
{
/// A boundary edge of the box between two Surface vertices of the same face (x = 0).
std::array<int, 2> faceEdge(BoxFixture& f)
{
  std::vector<std::array<int, 2>> edges;
  f.mesh.edges(edges);
  for (const auto& e : edges)
  {
    if (f.mesh.kind[e[0]] == VertexKind::Surface && f.mesh.kind[e[1]] == VertexKind::Surface &&
      f.mesh.points[e[0]][0] == 0.0 && f.mesh.points[e[1]][0] == 0.0)
    {
      return e;
    }
  }
  ADD_FAILURE() << "no edge on the face x = 0";
  return { { -1, -1 } };
}
} // namespace

TEST(EdgeCollapse, MidpointCollapseOfASurfaceEdgeStaysOnItsFace)
{
  BoxFixture f;
  const auto [a, b] = faceEdge(f);
  const Vec3 midpoint = 0.5 * (f.mesh.points[a] + f.mesh.points[b]);
  ASSERT_TRUE(collapseEdgeAtMidpoint(f.ctx, a, b, 0.0, 1e300));
  EXPECT_LT(f.mesh.vertexTet[a], 0);
  EXPECT_EQ(f.mesh.points[b][0], 0.0) << "b stays on the face";
  EXPECT_LT((f.mesh.points[b] - midpoint).norm(), 1e-12);
  f.expectValid();
}

TEST(EdgeCollapse, MidpointCollapseRespectsAFrozenBoundaryAndRidges)
{
  BoxFixture f;
  f.options.keepInputBoundary = true;
  const auto [a, b] = faceEdge(f);
  EXPECT_FALSE(collapseEdgeAtMidpoint(f.ctx, a, b, 0.0, 1e300));
  f.options.keepInputBoundary = false;
  // Ridge and corner vertices never move halfway, nor does an edge from the surface inwards.
  std::vector<std::array<int, 2>> edges;
  f.mesh.edges(edges);
  std::size_t tried = 0;
  for (const auto& e : edges)
  {
    const VertexKind k0 = f.mesh.kind[e[0]], k1 = f.mesh.kind[e[1]];
    const bool mixed = k0 != k1 || k0 == VertexKind::Ridge || k0 == VertexKind::Corner;
    if (mixed)
    {
      EXPECT_FALSE(collapseEdgeAtMidpoint(f.ctx, e[0], e[1], 0.0, 1e300));
      ++tried;
    }
  }
  EXPECT_GT(tried, 10u);
  f.expectValid();
}

TEST(Smoothing, LengthLimitsRefuseEveryMoveThatShortensOrLengthensAnEdge)
{
  // Displace an interior vertex so that smoothing wants to move it back.
  BoxFixture free, limited;
  int v = -1;
  for (std::size_t w = 0; w < free.mesh.points.size() && v < 0; ++w)
  {
    if (free.mesh.kind[w] == VertexKind::Interior)
    {
      v = static_cast<int>(w);
    }
  }
  ASSERT_GE(v, 0);
  for (BoxFixture* f : { &free, &limited })
  {
    f->mesh.points[v] += Vec3(0.05, 0.03, 0.02);
    f->mesh.setMetric(v, f->metric.at(f->mesh.points[v]));
    for (auto& q : f->mesh.qualityCache)
    {
      q = -1.0;
    }
  }
  const Vec3 displaced = free.mesh.points[v];
  EXPECT_TRUE(smoothVertex(free.ctx, v, SmoothingRules{})) << "an unlimited smoothing moves it";
  // shortEdge above and longEdge below every length: no edge may get shorter or longer.
  SmoothingRules frozen;
  frozen.lengths = { 10.0, 0.0 };
  EXPECT_FALSE(smoothVertex(limited.ctx, v, frozen));
  EXPECT_EQ(limited.mesh.points[v], displaced);
}

TEST(LocalReconnection, LengthLimitsRefuseSwapsThatMakeAnEdgeOutsideThem)
{
  // Interior vertices pushed off the grid (deterministic pattern): poor tets that swaps mend.
  auto distort = [](BoxFixture& f)
  {
    for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
    {
      if (f.mesh.kind[v] == VertexKind::Interior)
      {
        const double s = (v % 2 == 0) ? 0.09 : -0.09;
        f.mesh.points[v] += Vec3(s, -0.7 * s, 0.4 * s);
        f.mesh.setMetric(static_cast<int>(v), f.metric.at(f.mesh.points[v]));
      }
    }
    for (auto& q : f.mesh.qualityCache)
    {
      q = -1.0;
    }
  };
  BoxFixture free, limited, wide;
  for (BoxFixture* f : { &free, &limited, &wide })
  {
    distort(*f);
  }
  const std::size_t freeSwaps = reconnectionSweep(free.ctx, 1.0, 1e-3);
  ASSERT_GT(freeSwaps, 0u) << "a Kuhn-split grid has swaps that raise its worst quality";
  free.expectValid();
  // No new edge can be in [10, 0]: every swap makes one, so none is done.
  EXPECT_EQ(reconnectionSweep(limited.ctx, 1.0, 1e-3, EdgeLengthLimits{ 10.0, 0.0 }), 0u);
  EXPECT_EQ(limited.stats.swapped, 0u);
  // Limits every new edge meets change nothing.
  EXPECT_EQ(reconnectionSweep(wide.ctx, 1.0, 1e-3, EdgeLengthLimits{ 1e-6, 1e6 }), freeSwaps);
}

namespace
{
/// Moves interior vertex v of the fixture's box almost onto the plane of its opposite face in
/// one of its tets, keeping every tet of its ball positive; returns that tet's new quality
/// (1 when no such move was found).
double flattenOneTetOf(BoxFixture& f, int v)
{
  std::vector<int> ballV;
  f.mesh.ball(v, ballV);
  const Vec3 x = f.mesh.points[v];
  for (int t : ballV)
  {
    Vec3 g = Vec3::Zero();
    for (int w : f.mesh.tets[t])
    {
      if (w != v)
      {
        g += f.mesh.points[w] / 3.0;
      }
    }
    for (double fraction : { 0.99, 0.997, 0.999 })
    {
      f.mesh.points[v] = x + fraction * (g - x);
      bool positive = true;
      for (int u : ballV)
      {
        const auto& q = f.mesh.tets[u];
        positive = positive &&
          tetVolume(f.mesh.points[q[0]], f.mesh.points[q[1]], f.mesh.points[q[2]],
            f.mesh.points[q[3]]) > 0.0;
        f.mesh.qualityCache[u] = -1.0;
      }
      if (positive && f.ctx.tetQuality(t) < 0.02)
      {
        return f.ctx.tetQuality(t);
      }
    }
  }
  f.mesh.points[v] = x;
  for (int u : ballV)
  {
    f.mesh.qualityCache[u] = -1.0;
  }
  return 1.0;
}

double worstQuality(BoxFixture& f)
{
  double worst = 1.0;
  for (std::size_t t = 0; t < f.mesh.tets.size(); ++t)
  {
    if (f.mesh.alive(static_cast<int>(t)))
    {
      worst = std::min(worst, f.ctx.tetQuality(t));
    }
  }
  return worst;
}
} // namespace

TEST(SliverRemoval, RemovesTheInteriorVertexOfAFlatTetAtAnyEdgeLength)
{
  BoxFixture f;
  const auto e = f.interiorEdge();
  const double flat = flattenOneTetOf(f, e[0]);
  ASSERT_LT(flat, 0.02) << "the fixture could not flatten a tet";
  const double before = worstQuality(f);
  std::size_t vertices = 0;
  for (int t : f.mesh.vertexTet)
  {
    vertices += t >= 0 ? 1 : 0;
  }
  // Swaps and smoothing are not run: only the removal can repair the tet here.
  EXPECT_EQ(removeSliverVertices(f.ctx, 0.05), 1u);
  std::size_t after = 0;
  for (int t : f.mesh.vertexTet)
  {
    after += t >= 0 ? 1 : 0;
  }
  EXPECT_EQ(after, vertices - 1);
  EXPECT_GE(worstQuality(f), std::min(0.05, 2.0 * before));
  f.expectValid();
  // Nothing left below the threshold: a second call removes nothing.
  EXPECT_EQ(removeSliverVertices(f.ctx, 0.05), 0u);
}

TEST(SliverRemoval, LeavesAGoodMeshAlone)
{
  BoxFixture f;
  EXPECT_EQ(removeSliverVertices(f.ctx, 0.05), 0u); // the box's tets are all above 0.05
  f.expectValid();
}

TEST(CavityInsertion, InsertionAmongFlatTetsKeepsTheMeshValidWithBothShrinkRules)
{
  for (bool byOne : { false, true })
  {
    BoxFixture f;
    // The cleanup's state: interior points collapsed away at any quality, so the box is
    // filled by long flat tets between its surface points and cavities are large.
    std::vector<int> interior;
    for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
    {
      if (f.mesh.kind[v] == VertexKind::Interior)
      {
        interior.push_back(static_cast<int>(v));
      }
    }
    for (int round = 0; round < 3; ++round)
    {
      removeVertices(f.ctx, interior, 0.0, 1e300);
    }
    f.ctx.latticeCavities = byOne;
    std::size_t inserted = 0;
    int start = f.mesh.vertexTet[0];
    for (int i = 1; i <= 5; ++i)
    {
      for (int j = 1; j <= 5; ++j)
      {
        for (int k = 1; k <= 5; ++k)
        {
          const Vec3 p(i / 6.0 + 0.003 * j, j / 6.0 + 0.002 * k, k / 6.0 + 0.001 * i);
          int pv = -1;
          if (insertPoint(f.ctx, p, start, 0.5, &pv) == InsertStatus::Inserted)
          {
            ++inserted;
            start = f.mesh.vertexTet[pv];
          }
        }
      }
    }
    EXPECT_GT(inserted, 100u) << "lattice shrink rule: " << byOne;
    f.expectValid();
    std::string why;
    EXPECT_TRUE(f.mesh.checkConsistency(&why)) << why;
  }
}

namespace
{
/// True when p lies strictly inside the circumsphere of (x0..x3) in metric M.
bool insideMetricCircumsphere(const std::array<Vec3, 4>& x, const Mat3& M, const Vec3& p)
{
  Mat3 A;
  Vec3 rhs;
  for (int k = 1; k < 4; ++k)
  {
    const Vec3 u = x[k] - x[0];
    A.row(k - 1) = 2.0 * (M * u).transpose();
    rhs[k - 1] = u.dot(M * u);
  }
  const Vec3 c = A.inverse() * rhs; // centre - x0
  const Vec3 d = p - x[0] - c;
  return d.dot(M * d) < c.dot(M * c) * (1.0 - 1e-9);
}
} // namespace

TEST(CavityInsertion, TheCavityIsDelaunayInTheMeanOfThePointsMetricAndTheTets)
{
  // The point's own metric is isotropic (the analytic field), the vertices carry one ten times
  // finer along z: in M(p) alone the tets are flat, in the vertices' metric they are long.
  // A tet is in the cavity when p is inside its circumsphere in 0.5 M(p) + 0.5 (mean of its
  // vertices' metrics), so every tet left just outside the cavity must have p outside that
  // sphere. With M(p) alone, one of them (or more) has p inside it.
  BoxFixture f;
  const Metric fine(16.0, 16.0, 1600.0, 0.0, 0.0, 0.0);
  for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
  {
    f.mesh.setMetric(static_cast<int>(v), fine);
  }
  const Vec3 p(0.51, 0.47, 0.53);
  int pv = -1;
  std::vector<int> ball;
  ASSERT_EQ(insertPoint(f.ctx, p, f.mesh.vertexTet[0], 0.0, &pv, &ball), InsertStatus::Inserted);
  const Mat3 Mp = f.ctx.metricAt(p).matrix();
  std::size_t outside = 0;
  for (int t : ball)
  {
    const int lp = f.mesh.localIndex(t, pv);
    const int n = f.mesh.neighbours[t][lp];
    if (n < 0 || f.mesh.faceTag[t][lp] >= 0)
    {
      continue;
    }
    ++outside;
    std::array<Vec3, 4> x;
    Mat3 mean = Mat3::Zero();
    for (int k = 0; k < 4; ++k)
    {
      x[k] = f.mesh.points[f.mesh.tets[n][k]];
      mean += 0.25 * f.mesh.metrics[f.mesh.tets[n][k]].matrix();
    }
    EXPECT_FALSE(insideMetricCircumsphere(x, 0.5 * Mp + 0.5 * mean, p)) << "tet " << n;
  }
  EXPECT_GT(outside, 10u);
  f.expectValid();
}

TEST(SpatialOrder, RenumberingKeepsTheMeshItsBoundaryAndItsQuality)
{
  BoxFixture f;
  const std::size_t tets = f.mesh.liveTetCount();
  const std::size_t ridges = f.boundary.ridgeEdgeCount();
  const std::size_t corners = f.boundary.cornerCount();
  double qualitySum = 0.0;
  for (std::size_t t = 0; t < f.mesh.tets.size(); ++t)
  {
    qualitySum += f.mesh.alive(static_cast<int>(t)) ? f.ctx.tetQuality(t) : 0.0;
  }
  EXPECT_FALSE(reorderSpatially(f.ctx, tets + 1)); // below the size: untouched
  const std::vector<std::array<int, 4>> before = f.mesh.tets;
  ASSERT_TRUE(reorderSpatially(f.ctx, 0));
  EXPECT_NE(f.mesh.tets, before); // the box's numbering is not Morton order
  EXPECT_EQ(f.mesh.liveTetCount(), tets);
  EXPECT_EQ(f.boundary.ridgeEdgeCount(), ridges);
  EXPECT_EQ(f.boundary.cornerCount(), corners);
  std::string why;
  EXPECT_TRUE(f.mesh.checkConsistency(&why)) << why;
  double after = 0.0;
  for (std::size_t t = 0; t < f.mesh.tets.size(); ++t)
  {
    after += f.ctx.tetQuality(t);
  }
  EXPECT_NEAR(after, qualitySum, 1e-9 * qualitySum);
  f.expectValid();
  // The renumbered mesh still adapts: a removal and an insertion keep it consistent.
  const auto edge = f.interiorEdge();
  EXPECT_TRUE(collapseEdge(f.ctx, edge[0], edge[1], 0.0, 1e300));
  int pv = -1;
  EXPECT_EQ(insertPoint(f.ctx, Vec3(0.41, 0.43, 0.47), f.mesh.vertexTet[edge[1]], 0.1, &pv),
    InsertStatus::Inserted);
  EXPECT_TRUE(f.mesh.checkConsistency(&why)) << why;
  f.expectValid();
}

namespace
{
/// The fixture's vertex at p (a grid point).
int vertexAt(const BoxFixture& f, const Vec3& p)
{
  for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
  {
    if ((f.mesh.points[v] - p).norm() < 1e-12)
    {
      return static_cast<int>(v);
    }
  }
  ADD_FAILURE() << "no grid point at " << p.transpose();
  return -1;
}

/// Moves vertex v to p and forgets the cached qualities.
void placeVertex(BoxFixture& f, int v, const Vec3& p)
{
  f.mesh.points[v] = p;
  f.mesh.setMetric(v, f.metric.at(p));
  for (auto& q : f.mesh.qualityCache)
  {
    q = -1.0;
  }
}
} // namespace

TEST(Smoothing, LengthenEdgeMovesASurfacePointAwayFromTheRidgeOnItsFace)
{
  BoxFixture f;
  auto vertexAt = [&](const Vec3& p) { return ::vertexAt(f, p); };
  // A face point of x = 0 pushed towards its ridge neighbour on y = 0: a short surface-ridge
  // edge, as surface points next to kept ridges are left.
  const int s = vertexAt(Vec3(0.0, 0.25, 0.5));
  const int r = vertexAt(Vec3(0.0, 0.0, 0.5));
  const int corner = vertexAt(Vec3(0.0, 0.0, 0.0));
  ASSERT_EQ(f.mesh.kind[s], VertexKind::Surface);
  ASSERT_EQ(f.mesh.kind[r], VertexKind::Ridge);
  placeVertex(f, s, Vec3(0.0, 0.08, 0.5));
  const double before = f.ctx.edgeLength(s, r);
  ASSERT_NEAR(before, 0.32, 1e-9);
  EXPECT_FALSE(lengthenEdge(f.ctx, s, r, 0.3, 0.15)) << "already longer than the target";
  EXPECT_FALSE(lengthenEdge(f.ctx, corner, r, 2.0, 0.15)) << "corners never move";
  ASSERT_TRUE(lengthenEdge(f.ctx, s, r, 0.7, 0.15));
  EXPECT_EQ(f.mesh.points[s][0], 0.0) << "stays on its face";
  EXPECT_GT(f.ctx.edgeLength(s, r), before);
  EXPECT_LE(f.ctx.edgeLength(s, r), 0.7 + 1e-9);
  f.expectValid();
}

TEST(WorstTetRepair, RaisesTheWorstQualityOfADisplacedVertexAndKeepsCornersAndLengths)
{
  BoxFixture f;
  const int v = f.interiorEdge()[0];
  ASSERT_LT(flattenOneTetOf(f, v), 0.02) << "the fixture could not flatten a tet";
  f.expectValid();
  const double before = worstQuality(f);
  // Length limits no move can keep (every edge would have to stay as it is): nothing moves.
  const Vec3 displaced = f.mesh.points[v];
  EXPECT_FALSE(raiseWorstQuality(f.ctx, v, EdgeLengthLimits{ 10.0, 0.0 }));
  EXPECT_EQ(f.mesh.points[v], displaced);
  EXPECT_GT(repairWorstTets(f.ctx, 0.4, EdgeLengthLimits{}), 0u);
  EXPECT_GT(worstQuality(f), before + 0.2);
  f.expectValid();
  // Corners never move.
  for (std::size_t w = 0; w < f.mesh.points.size(); ++w)
  {
    if (f.mesh.kind[w] == VertexKind::Corner)
    {
      EXPECT_FALSE(raiseWorstQuality(f.ctx, static_cast<int>(w), EdgeLengthLimits{}));
    }
  }
}

TEST(Smoothing, LengthenEdgeShortensNoOtherEdgeBelowTheTarget)
{
  // An interior point pushed towards its +x neighbour (edge 0.2). Lengthening that edge to
  // 0.9 is possible; to 1.2 every trial would bring the -x neighbour to 0.8 - 1.3 (from 1.8):
  // a move may only leave the other edges at the target or beyond, or no shorter than they
  // were (the old rule, "no shorter than this edge", took the full move).
  for (const double target : { 0.9, 1.2 })
  {
    BoxFixture f;
    const int v = vertexAt(f, Vec3(0.5, 0.5, 0.5));
    const int other = vertexAt(f, Vec3(0.75, 0.5, 0.5));
    placeVertex(f, v, Vec3(0.7, 0.5, 0.5));
    ASSERT_NEAR(f.ctx.edgeLength(v, other), 0.2, 1e-9);
    std::vector<int> ball, nbrs;
    f.mesh.ball(v, ball);
    f.mesh.neighboursFromBall(v, ball, nbrs);
    std::vector<double> before;
    for (int j : nbrs)
    {
      before.push_back(f.ctx.edgeLength(v, j));
    }
    const bool moved = lengthenEdge(f.ctx, v, other, target, 0.0);
    EXPECT_EQ(moved, target < 1.0) << "target " << target;
    for (std::size_t k = 0; k < nbrs.size(); ++k)
    {
      if (nbrs[k] != other)
      {
        EXPECT_GE(f.ctx.edgeLength(v, nbrs[k]), std::min(before[k], target) - 1e-9)
          << "target " << target << ", neighbour " << nbrs[k];
      }
    }
    f.expectValid();
  }
}

TEST(MeshOptimization, RemoveEdgesShorterThanLengthensOrCollapsesTheLastShortEdges)
{
  BoxFixture f;
  const int v = vertexAt(f, Vec3(0.5, 0.5, 0.5));
  const int other = vertexAt(f, Vec3(0.75, 0.5, 0.5));
  placeVertex(f, v, Vec3(0.65, 0.5, 0.5));
  f.expectValid();
  const EdgeLengthLimits limits{ 0.7, 2.5 };
  ASSERT_LT(f.ctx.edgeLength(v, other), limits.shortest);
  EXPECT_EQ(removeEdgesShorterThan(f.ctx, limits, 0.05), 1u);
  std::vector<std::array<int, 2>> edges;
  f.mesh.edges(edges);
  for (const auto& e : edges)
  {
    EXPECT_GE(f.ctx.edgeLength(e[0], e[1]), limits.shortest - 1e-9);
  }
  f.expectValid();
  EXPECT_EQ(removeEdgesShorterThan(f.ctx, limits, 0.05), 0u) << "nothing left to do";
}

namespace
{
std::size_t edgesLongerThan(BoxFixture& f, double longest)
{
  std::vector<std::array<int, 2>> edges;
  f.mesh.edges(edges);
  std::size_t n = 0;
  for (const auto& e : edges)
  {
    n += f.ctx.edgeLength(e[0], e[1]) > longest ? 1 : 0;
  }
  return n;
}
} // namespace

TEST(AdaptContext, VertexCapCountsLiveVerticesOnly)
{
  // Removed vertices keep their ids: a cap on ids would let a split / collapse churn use up
  // the budget of a later re-placement.
  BoxFixture f;
  const std::size_t n = f.mesh.points.size();
  f.ctx.maxVertices = n + 10;
  EXPECT_EQ(f.ctx.verticesLeft(), 10u);
  std::vector<int> interior;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (f.mesh.kind[v] == VertexKind::Interior)
    {
      interior.push_back(static_cast<int>(v));
    }
  }
  const std::size_t removed = removeVertices(f.ctx, interior, 0.0, 1e300);
  ASSERT_GT(removed, 0u);
  EXPECT_EQ(f.mesh.points.size(), n) << "ids are not reused";
  EXPECT_EQ(f.ctx.verticesLeft(), 10u + removed);
  EXPECT_FALSE(f.ctx.atVertexCap());
  f.expectValid();
}

TEST(MeshOptimization, RemoveEdgesLongerThanSplitsTheLastLongEdges)
{
  BoxFixture f; // unit-length grid edges; each cube's body diagonal is sqrt(3) long
  f.ctx.maxVertices = 1000;
  const EdgeLengthLimits limits{ 0.4, 1.5 };
  const std::size_t diagonals = edgesLongerThan(f, limits.longest);
  ASSERT_EQ(diagonals, 64u);
  const std::size_t vertices = f.mesh.points.size();
  EXPECT_EQ(removeEdgesLongerThan(f.ctx, limits, 0.05), diagonals);
  EXPECT_EQ(edgesLongerThan(f, limits.longest), 0u);
  EXPECT_EQ(f.mesh.points.size(), vertices + diagonals) << "each split at the cube's centre";
  f.expectValid();
  EXPECT_EQ(removeEdgesLongerThan(f.ctx, limits, 0.05), 0u) << "nothing left to do";
}

TEST(MeshOptimization, RemoveEdgesLongerThanSwapsWhereTheSplitPointWouldBeTooClose)
{
  // Three tets around the edge a = (0, 0, -1), b = (0, 0, 1), of length 2 in the unit metric;
  // its midpoint is 0.5 from each ring point, closer than the shortest edge allowed, so the
  // edge goes by the 3-2 swap (two tets on the ring triangle; no new edge).
  const std::vector<Vec3> points{ Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(0.5, 0, 0),
    Vec3(-0.25, 0.433, 0), Vec3(-0.25, -0.433, 0) };
  std::vector<std::array<int, 4>> tets{ { { 0, 1, 2, 3 } }, { { 0, 1, 3, 4 } },
    { { 0, 1, 4, 2 } } };
  for (auto& t : tets)
  {
    if (tetVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0.0)
    {
      std::swap(t[2], t[3]);
    }
  }
  MutableTetMesh mesh;
  ASSERT_TRUE(mesh.build(points, tets, nullptr));
  AnalyticMetric metric{ AnalyticMetricKind::Uniform, 1.0, 1.0 };
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    mesh.setMetric(static_cast<int>(v), metric.at(points[v]));
  }
  BoundaryModel boundary;
  boundary.build(mesh, 30.0, nullptr, nullptr);
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, metric, options, stats, progress };
  ctx.maxVertices = 100;
  const EdgeLengthLimits limits{ 0.9, 1.5 };
  EXPECT_EQ(removeEdgesLongerThan(ctx, limits, 0.05), 1u);
  EXPECT_EQ(mesh.liveTetCount(), 2u);
  EXPECT_LT(mesh.localIndex(mesh.vertexTet[0], 1), 0) << "a and b no longer share a tet";
  EXPECT_EQ(mesh.points.size(), points.size()) << "no split";
}

TEST(WallTraces, ARayMeetsAWallAtARightAngleWithinReach)
{
  BoxFixture f; // h = 0.25: one step of spacing 1 is 0.25
  LatticeRay ray;
  ray.from = Vec3(0.3, 0.55, 0.45);
  ray.direction = Vec3(-1.0, 0.0, 0.0);
  ray.tet = locatePoint(f.mesh, ray.from, 0);
  ASSERT_GE(ray.tet, 0);
  const WallTrace trace = traceOnWall(f.ctx, ray, 1.0);
  ASSERT_TRUE(trace.found);
  EXPECT_LT((trace.point - Vec3(0.0, 0.55, 0.45)).norm(), 1e-12);
  EXPECT_NEAR(trace.steps, 1.2, 1e-9);
  // At 45 deg to the walls it meets: no trace.
  LatticeRay oblique = ray;
  oblique.direction = Vec3(-1.0, -1.0, 0.0).normalized();
  EXPECT_FALSE(traceOnWall(f.ctx, oblique, 1.0).found);
  // A wall beyond 1.8 steps: no trace.
  LatticeRay far = ray;
  far.from = Vec3(0.48, 0.55, 0.45);
  far.tet = locatePoint(f.mesh, far.from, 0);
  EXPECT_FALSE(traceOnWall(f.ctx, far, 1.0).found);
}

TEST(WallTraces, TheNearestPatchPointMovesOntoTheTraceWithItsWeight)
{
  BoxFixture f;
  LatticeRay ray;
  ray.from = Vec3(0.3, 0.55, 0.45);
  ray.direction = Vec3(-1.0, 0.0, 0.0);
  ray.tet = locatePoint(f.mesh, ray.from, 0);
  ray.weight = 0.1;
  const int nearest = vertexAt(f, Vec3(0.0, 0.5, 0.5));
  ASSERT_EQ(f.mesh.kind[nearest], VertexKind::Surface);
  EXPECT_EQ(snapSurfaceToWallTraces(f.ctx, { ray }, 1.0), 1u);
  EXPECT_LT((f.mesh.points[nearest] - Vec3(0.0, 0.55, 0.45)).norm(), 1e-12);
  EXPECT_EQ(f.ctx.weightOf(nearest), 0.1);
  f.expectValid();
  // The same trace again (as the second fill meets it): the point already there is taken,
  // in place, and no other point moves.
  const std::vector<Vec3> before = f.mesh.points;
  EXPECT_EQ(snapSurfaceToWallTraces(f.ctx, { ray }, 1.0), 1u);
  EXPECT_EQ(f.mesh.points, before);
  // With a frozen boundary nothing moves.
  BoxFixture frozen;
  frozen.options.keepInputBoundary = true;
  ray.tet = locatePoint(frozen.mesh, ray.from, 0);
  EXPECT_EQ(snapSurfaceToWallTraces(frozen.ctx, { ray }, 1.0), 0u);
}

TEST(WorstTetRepair, WiderLengthLimitsLetTheWorstTetRiseFurther)
{
  // The last stage's mending (MeshAdapter.cxx kMendBelowQuality, any length) relies
  // on this: kept to the band, a flattened tet's vertex cannot go as far as it needs.
  double raised[2] = { 0.0, 0.0 };
  const EdgeLengthLimits limits[2] = { { 0.7071067811865476, 1.4142135623730951 }, { 0.5, 2.0 } };
  for (int k = 0; k < 2; ++k)
  {
    BoxFixture f;
    const int v = f.interiorEdge()[0];
    ASSERT_LT(flattenOneTetOf(f, v), 0.02);
    repairWorstTets(f.ctx, 0.4, limits[k]);
    raised[k] = worstQuality(f);
    f.expectValid();
  }
  // Measured: 0.656 kept to the band, 0.743 within [0.5, 2].
  EXPECT_GT(raised[1], raised[0] + 0.05) << "band " << raised[0] << ", [0.5, 2] " << raised[1];
}

TEST(WorstTetRepair, MendPoorTetsSwapsOrCollapsesAwayAFlatTetWithinItsLimits)
{
  BoxFixture f;
  const int v = f.interiorEdge()[0];
  ASSERT_LT(flattenOneTetOf(f, v), 0.02) << "the fixture could not flatten a tet";
  const std::vector<Vec3> flattened = f.mesh.points;
  const std::vector<std::array<int, 4>> tets = f.mesh.tets;
  // Limits no new edge and no move can keep: nothing changes.
  EXPECT_EQ(mendPoorTets(f.ctx, 0.3, EdgeLengthLimits{ 10.0, 0.0 }), 0u);
  EXPECT_EQ(f.mesh.points, flattened);
  EXPECT_EQ(f.mesh.tets, tets);
  // Unlimited: the flat tet goes by a swap or a collapse (tried before any move), and no
  // tet is left below the threshold.
  const std::size_t topology = f.stats.swapped + f.stats.collapsed;
  EXPECT_GT(mendPoorTets(f.ctx, 0.3, EdgeLengthLimits{}), 0u);
  EXPECT_GT(f.stats.swapped + f.stats.collapsed, topology);
  EXPECT_GE(worstQuality(f), 0.3);
  f.expectValid();
  // Nothing below: nothing to do.
  const std::vector<Vec3> mended = f.mesh.points;
  EXPECT_EQ(mendPoorTets(f.ctx, 0.3, EdgeLengthLimits{}), 0u);
  EXPECT_EQ(f.mesh.points, mended);
}

TEST(EdgeSplit, ASurfaceSplitWhoseMidpointMakesAPoorTetTriesPointsNearerItsEnds)
{
  // A surface edge of the face x = 0 (2.5 metric units long) whose shell has an interior
  // vertex moved next to the edge's midpoint: the tets a split there makes with it are flat.
  struct Setup
  {
    BoxFixture f;
    int a = -1, b = -1, r = -1;
    Setup()
    {
      f.metric = AnalyticMetric{ AnalyticMetricKind::Uniform, 0.1, 0.1 };
      for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
      {
        f.mesh.setMetric(static_cast<int>(v), f.metric.at(f.mesh.points[v]));
      }
      std::vector<std::array<int, 2>> edges;
      f.mesh.edges(edges);
      for (const auto& e : edges)
      {
        if (f.mesh.points[e[0]][0] != 0.0 || f.mesh.points[e[1]][0] != 0.0 ||
          f.mesh.kind[e[0]] != VertexKind::Surface || f.mesh.kind[e[1]] != VertexKind::Surface)
        {
          continue;
        }
        std::vector<int> shell;
        f.mesh.shell(e[0], e[1], shell);
        for (int t : shell)
        {
          for (int v : f.mesh.tets[t])
          {
            if (f.mesh.kind[v] == VertexKind::Interior && r < 0)
            {
              a = e[0], b = e[1], r = v;
            }
          }
        }
        if (r >= 0)
        {
          break;
        }
      }
      const Vec3 mid = 0.5 * (f.mesh.points[a] + f.mesh.points[b]);
      placeVertex(f, r, mid + 0.15 * (f.mesh.points[r] - mid));
    }
    /// Parameter of the split point along (a, b), or -1 if refused.
    double split(double minQuality)
    {
      const int pv = splitEdge(f.ctx, a, b, minQuality, 0.0);
      if (pv < 0)
      {
        return -1.0;
      }
      EXPECT_EQ(f.mesh.points[pv][0], 0.0) << "on the face";
      EXPECT_EQ(f.mesh.kind[pv], VertexKind::Surface);
      f.expectValid();
      const Vec3 ab = f.mesh.points[b] - f.mesh.points[a];
      return (f.mesh.points[pv] - f.mesh.points[a]).dot(ab) / ab.squaredNorm();
    }
  };
  ASSERT_GE(Setup().r, 0) << "no face edge with an interior ring vertex";
  // The most demanding floor any split meets: reached off the midpoint, so the midpoint failed
  // it and a retry passed.
  double best = -1.0;
  for (double q = 0.6; q > 0.0 && best < 0.0; q -= 0.02)
  {
    Setup s;
    s.f.expectValid();
    const std::size_t vertices = s.f.mesh.points.size();
    best = s.split(q);
    EXPECT_EQ(s.f.mesh.points.size(), vertices + (best >= 0.0 ? 1 : 0))
      << "refused tries leave no vertex behind";
  }
  ASSERT_GE(best, 0.0);
  EXPECT_GT(std::abs(best - 0.5), 0.1) << "split at " << best;
  // Without a floor the midpoint itself is taken.
  Setup plain;
  EXPECT_NEAR(plain.split(0.0), 0.5, 1e-9);
}

TEST(WorstTetRepair, SkipsTetsWhoseBallsDidNotChangeSinceTheGivenClock)
{
  BoxFixture f;
  const int v = f.interiorEdge()[0];
  ASSERT_LT(flattenOneTetOf(f, v), 0.02) << "the fixture could not flatten a tet";
  placeVertex(f, v, f.mesh.points[v]); // the flattening itself is not a mesh change
  const std::vector<Vec3> flattened = f.mesh.points;
  // Nothing changed after the current clock: every poor tet is skipped.
  EXPECT_EQ(repairWorstTets(f.ctx, 0.4, EdgeLengthLimits{}, f.mesh.changeClock), 0u);
  EXPECT_EQ(f.mesh.points, flattened);
  // A move in the flat tet's ball makes it a candidate again.
  f.mesh.touchTets({ f.mesh.vertexTet[v] });
  EXPECT_GT(repairWorstTets(f.ctx, 0.4, EdgeLengthLimits{}, f.mesh.changeClock - 1), 0u);
  f.expectValid();
}
