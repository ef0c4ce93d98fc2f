#include "adapt/Smoothing.h"

#include "adapt/VertexMove.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
/// Mean of the ideal apexes of v's ball: for each tet, the centroid of the face opposite v
/// plus the height of the unit regular tet along that face's metric normal (metric of v).
/// Each apex would make its tet regular and unit; their mean balances shape and size, which
/// the unit-length target alone (edges only) does not see.
Vec3 idealApexTarget(const MutableTetMesh& mesh, int v, const std::vector<int>& ballV)
{
  const Vec3& x = mesh.points[v];
  const Mat3 inverseMetric = mesh.metrics[v].matrix().inverse();
  const double unitTetHeight = std::sqrt(2.0 / 3.0);
  Vec3 sum = Vec3::Zero();
  for (int t : ballV)
  {
    Vec3 face[3];
    int k = 0;
    for (int u : mesh.tets[t])
    {
      if (u != v)
      {
        face[k++] = mesh.points[u];
      }
    }
    Vec3 normal = (face[1] - face[0]).cross(face[2] - face[0]);
    if (normal.dot(x - face[0]) < 0.0)
    {
      normal = -normal;
    }
    // Unit metric normal: the direction M^-1 n, scaled to metric length 1.
    const Vec3 d = inverseMetric * normal;
    const double metricLength = std::sqrt(std::max(1e-300, normal.dot(d)));
    sum += (face[0] + face[1] + face[2]) / 3.0 + (unitTetHeight / metricLength) * d;
  }
  return sum / static_cast<double>(ballV.size());
}

} // namespace

bool smoothVertex(AdaptContext& ctx, int v, const SmoothingRules& rules)
{
  MutableTetMesh& mesh = ctx.mesh;
  const MoveSite site(ctx, v);
  if (!site.movable())
  {
    return false;
  }
  const std::vector<int>& ballV = site.ball;
  const std::vector<int>& nbrs = site.neighbours;
  const MoveConstraint& constraint = site.constraint;
  double oldMin = 1e300, oldSum = 0.0;
  for (int t : ballV)
  {
    const double q = ctx.tetQuality(t);
    oldMin = std::min(oldMin, q);
    oldSum += q;
  }
  // A ball whose worst tet is already good may trade that tet for the mean, down to the
  // floor: min-only acceptance freezes vertices whose worst tet is fine but whose others
  // are not (mean quality stalled near 0.86 on cube-linear).
  const bool meanMode = oldMin >= rules.meanAbove;
  const double floor3 = meanMode ? rules.meanAbove * rules.meanAbove * rules.meanAbove : 0.0;
  // A relative margin keeps a null move (p == x, e.g. a projection back onto the same
  // point) from passing on the rounding of the cube.
  const double oldMin3 = oldMin * oldMin * oldMin * (1.0 + 1e-9);
  const Vec3 x = mesh.points[v];
  auto keepsLengths = [&](const Vec3& p, const Metric& m)
  {
    if (!rules.lengths.active())
    {
      return true;
    }
    for (int j : nbrs)
    {
      const double after = edgeLength(m, mesh.metrics[j], mesh.points[j] - p);
      if (!rules.lengths.allowsChange(ctx.edgeLength(v, j), after))
      {
        return false;
      }
    }
    return true;
  };
  // A ridge vertex is pulled by its two ridge neighbours only.
  const bool ridge = mesh.kind[v] == VertexKind::Ridge;
  Vec3 target = Vec3::Zero();
  int count = 0;
  for (int j : ridge ? constraint.ridgeNeighbours() : nbrs)
  {
    const double l = ctx.edgeLength(v, j);
    if (!(l > 0.0))
    {
      continue;
    }
    target += mesh.points[j] + (x - mesh.points[j]) / l;
    ++count;
  }
  if (count == 0)
  {
    return false;
  }
  target /= count;
  target = 0.5 * (target + idealApexTarget(mesh, v, ballV));
  for (double w : { 1.0, 0.5, 0.25 })
  {
    const Vec3 p = constraint.apply(x + w * (target - x));
    const Metric m = ctx.metricAt(p);
    double newSum = 0.0;
    const double newMin3 = worstQualityCubed(
      ctx, v, ballV, p, m, meanMode ? floor3 : oldMin3, meanMode ? &newSum : nullptr);
    const bool better =
      newMin3 > oldMin3 || (meanMode && newMin3 > floor3 && newSum > oldSum * (1.0 + 1e-9));
    if (better && keepsLengths(p, m))
    {
      moveVertex(ctx, v, ballV, p, m);
      ++ctx.stats.smoothed;
      return true;
    }
  }
  return false;
}

bool lengthenEdge(AdaptContext& ctx, int v, int other, double target, double minQuality)
{
  MutableTetMesh& mesh = ctx.mesh;
  const double l = ctx.edgeLength(v, other);
  if (!(l > 0.0) || l >= target)
  {
    return false;
  }
  const MoveSite site(ctx, v);
  if (!site.movable())
  {
    return false;
  }
  double oldMin = 1e300;
  for (int t : site.ball)
  {
    oldMin = std::min(oldMin, ctx.tetQuality(t));
  }
  const double floorQ = std::min(oldMin, minQuality);
  const double floor3 = floorQ * floorQ * floorQ;
  const Vec3 x = mesh.points[v];
  const Vec3 away = x - mesh.points[other];
  for (double w : { 1.0, 0.5, 0.25 })
  {
    const Vec3 p = site.constraint.apply(x + w * (target / l - 1.0) * away);
    const Metric m = ctx.metricAt(p);
    const double after = edgeLength(m, mesh.metrics[other], mesh.points[other] - p);
    if (!(after > l))
    {
      continue;
    }
    // No other edge of v may end up shorter than the target unless it already was, and then
    // not shorter than it was (allowing them down to this edge's length made the last
    // short edges of a lattice trade places: 0.371, 0.377, 0.382 ... on cube-linear from an
    // 8^3 box). (Bounding the ones it lengthens as well, by the collapse's longest edge, was
    // measured worse: cube-linear orthogonal min Q 0.36 -> 0.13, twist coarsening 0.18 -> 0.12.)
    bool shortens = false;
    for (int j : site.neighbours)
    {
      if (j != other)
      {
        const double before = ctx.edgeLength(v, j);
        shortens =
          shortens || edgeLength(m, mesh.metrics[j], mesh.points[j] - p) < std::min(before, target);
      }
    }
    if (!shortens && worstQualityCubed(ctx, v, site.ball, p, m, floor3) > floor3)
    {
      moveVertex(ctx, v, site.ball, p, m);
      ++ctx.stats.smoothed;
      return true;
    }
  }
  return false;
}

std::size_t smoothingSweep(AdaptContext& ctx, double qualityBelow, const SmoothingRules& rules)
{
  MutableTetMesh& mesh = ctx.mesh;
  // Vertices of tets below the threshold, in id order; a vertex whose ball did not change
  // since the previous sweep would fail again.
  const std::uint64_t since = ctx.sweeps.smoothing;
  ctx.sweeps.smoothing = mesh.changeClock;
  std::vector<char> mark(mesh.points.size(), 0);
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (mesh.alive(t) && ctx.tetQuality(t) < qualityBelow)
    {
      for (int v : mesh.tets[t])
      {
        if (mesh.changedSince(v, since))
        {
          mark[v] = 1;
        }
      }
    }
  }
  std::size_t moved = 0;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    if (mark[v] && mesh.vertexTet[v] >= 0)
    {
      ctx.poll();
      moved += smoothVertex(ctx, v, rules) ? 1 : 0;
    }
  }
  return moved;
}

} // namespace metricalign
