#include "adapt/LatticeWallTraces.h"

#include "adapt/EdgeCollapse.h"
#include "adapt/LocalReconnection.h"
#include "adapt/VertexMove.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace metricalign
{

namespace
{
/// Farthest wall a trace is taken from, in steps: a row's last node keeps 0.7 steps from the
/// wall, so the wall lies within 1.7 steps of it. (1.6 missed the rows with gaps of 1.6-1.7:
/// cube-linear from 8^3-20^3 boxes 91.7-95.6% in band and 54.8-62.4% right-corner tets,
/// against 93.2-95.6% and 56.5-62.0% now.)
constexpr double kMaxTraceSteps = 1.8;
/// Cosine of the largest metric angle between a ray and its wall's normal.
constexpr double kMinNormalCos = 0.94; // 20 deg
/// Largest metric distance (steps) a surface point moves onto a trace.
constexpr double kMaxSnapSteps = 0.7;
/// A trace with a snapped point, ridge or corner nearer than this (steps) is already realised.
constexpr double kRealisedSteps = 0.3;
/// Smallest mean ratio (cubed) the moved point's ball keeps.
constexpr double kMinBallQualityCubed = 1e-15;

/// Where a ray leaves the domain: the boundary face crossed (tet, face), the point.
struct WallHit
{
  int tet = -1;
  int face = -1;
  Vec3 point;
};

/// Walks the ray through the tets (exit face: the nearest plane the ray leaves by) until it
/// crosses a tagged face, at most `maxLength` (world) from its start.
WallHit castRay(const MutableTetMesh& mesh, const LatticeRay& ray, double maxLength)
{
  WallHit hit;
  int t = ray.tet;
  for (int steps = 0; steps < 256 && t >= 0 && mesh.alive(t); ++steps)
  {
    const auto& v = mesh.tets[t];
    int exitFace = -1;
    double exitAt = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
    {
      const Vec3& a = mesh.points[v[(i + 1) & 3]];
      Vec3 n = (mesh.points[v[(i + 2) & 3]] - a).cross(mesh.points[v[(i + 3) & 3]] - a);
      if (n.dot(mesh.points[v[i]] - a) > 0.0)
      {
        n = -n; // outward
      }
      const double towards = n.dot(ray.direction);
      if (towards > 0.0)
      {
        const double at = n.dot(a - ray.from) / towards;
        if (at < exitAt)
        {
          exitAt = at;
          exitFace = i;
        }
      }
    }
    if (exitFace < 0 || exitAt > maxLength)
    {
      return hit;
    }
    if (mesh.isBoundaryFace(t, exitFace))
    {
      hit.tet = t;
      hit.face = exitFace;
      hit.point = ray.from + exitAt * ray.direction;
      return hit;
    }
    t = mesh.neighbours[t][exitFace];
  }
  return hit;
}

/// Metric cosine between direction d and the metric normal of the plane with normal n.
double normalCosine(const Metric& m, const Vec3& d, const Vec3& n)
{
  const Mat3& M = m.matrix();
  const double dd = d.dot(M * d);
  const double nn = n.dot(M.inverse() * n);
  return dd > 0.0 && nn > 0.0 ? std::abs(d.dot(n)) / std::sqrt(dd * nn) : 0.0;
}

/// The surface point nearest `target` (metric m) among the crossed face's vertices and their
/// neighbours that can move there (on its patch), not yet snapped; -1 if none is within
/// kMaxSnapSteps, or if the trace is already realised.
int nearestSurfacePoint(AdaptContext& ctx, const WallHit& hit, const Vec3& target, const Metric& m,
  double spacing, const std::vector<char>& snapped)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> candidates, ball, nbrs;
  for (int k = 1; k < 4; ++k)
  {
    const int v = mesh.tets[hit.tet][(hit.face + k) & 3];
    candidates.push_back(v);
    mesh.ball(v, ball);
    mesh.neighboursFromBall(v, ball, nbrs);
    candidates.insert(candidates.end(), nbrs.begin(), nbrs.end());
  }
  int best = -1;
  double bestDistance = kMaxSnapSteps * spacing;
  for (int v : candidates)
  {
    const double d = m.length(mesh.points[v] - target);
    if (mesh.kind[v] != VertexKind::Surface || snapped[v])
    {
      if (d < kRealisedSteps * spacing)
      {
        return -1; // a snapped point, ridge or corner is already there
      }
      continue;
    }
    if (d < bestDistance || (d == bestDistance && best >= 0 && v < best))
    {
      MoveSite site(ctx, v);
      if (site.movable() && site.constraint.apply(target).isApprox(target, 1e-9))
      {
        best = v;
        bestDistance = d;
      }
    }
  }
  return best;
}
/// Surface points left between traces (closer than kClearSteps to a snapped point, not
/// snapped themselves) are collapsed onto the nearest snapped one they may reach: the wall's
/// points are then the traces wherever the lattice left one.
void removeBetweenTraces(AdaptContext& ctx, const std::vector<char>& snapped, double spacing)
{
  constexpr double kClearSteps = 0.75;
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> ball, nbrs;
  for (int v = 0; v < static_cast<int>(snapped.size()); ++v)
  {
    if (snapped[v] || mesh.vertexTet[v] < 0 || mesh.kind[v] != VertexKind::Surface)
    {
      continue;
    }
    ctx.poll();
    mesh.ball(v, ball);
    mesh.neighboursFromBall(v, ball, nbrs);
    std::vector<std::pair<double, int>> near;
    for (int n : nbrs)
    {
      if (static_cast<std::size_t>(n) < snapped.size() && snapped[n])
      {
        const double l = ctx.edgeLength(v, n);
        if (l < kClearSteps * spacing)
        {
          near.push_back({ l, n });
        }
      }
    }
    std::sort(near.begin(), near.end());
    for (const auto& [l, n] : near)
    {
      (void)l;
      if (collapseEdge(ctx, v, n, 0.0, 1e300, ball))
      {
        break;
      }
    }
  }
}
/// A wall cell's diagonal must join the traces its regular tet uses, which are the heavy ones
/// (the power test makes each cell's regular tet on its heavy corners): a boundary edge joining
/// two light traces is the other diagonal, and is flipped (any valid re-triangulation of its
/// shell: the lattice's cavities re-make it).
std::size_t flipWallDiagonals(AdaptContext& ctx, const std::vector<signed char>& heavyTrace)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> ball, nbrs;
  std::size_t flipped = 0;
  auto light = [&](int v)
  { return static_cast<std::size_t>(v) < heavyTrace.size() && heavyTrace[v] == 0; };
  for (int a = 0; a < static_cast<int>(heavyTrace.size()); ++a)
  {
    if (!light(a) || mesh.vertexTet[a] < 0)
    {
      continue;
    }
    ctx.poll();
    mesh.ball(a, ball);
    mesh.neighboursFromBall(a, ball, nbrs);
    for (int b : nbrs)
    {
      if (b > a && light(b) && swapBoundaryEdge(ctx, a, b, -1.0))
      {
        ++flipped;
        break; // a's ball changed
      }
    }
  }
  return flipped;
}
} // namespace

WallTrace traceOnWall(AdaptContext& ctx, const LatticeRay& ray, double spacing)
{
  MutableTetMesh& mesh = ctx.mesh;
  WallTrace trace;
  const Metric m0 = ctx.metricAt(ray.from);
  const double unitWorld = 1.0 / std::max(m0.length(ray.direction), 1e-300);
  const WallHit hit = castRay(mesh, ray, kMaxTraceSteps * spacing * unitWorld);
  if (hit.tet < 0)
  {
    return trace;
  }
  const auto& fv = mesh.tets[hit.tet];
  const Vec3& a = mesh.points[fv[(hit.face + 1) & 3]];
  const Vec3 n =
    (mesh.points[fv[(hit.face + 2) & 3]] - a).cross(mesh.points[fv[(hit.face + 3) & 3]] - a);
  if (normalCosine(m0, ray.direction, n) < kMinNormalCos)
  {
    return trace;
  }
  trace.found = true;
  trace.point = ctx.boundary.projectToSurface(hit.point, mesh.faceTag[hit.tet][hit.face]);
  trace.steps = edgeLength(m0, ctx.metricAt(trace.point), trace.point - ray.from) / spacing;
  trace.tet = hit.tet;
  trace.face = hit.face;
  return trace;
}

std::size_t snapSurfaceToWallTraces(
  AdaptContext& ctx, const std::vector<LatticeRay>& rays, double spacing)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (ctx.options.keepInputBoundary)
  {
    return 0;
  }
  std::vector<char> snapped(mesh.points.size(), 0);
  std::vector<signed char> heavyTrace(mesh.points.size(), -1);
  std::size_t moved = 0;
  for (const LatticeRay& ray : rays)
  {
    ctx.poll();
    const WallTrace trace = traceOnWall(ctx, ray, spacing);
    if (!trace.found)
    {
      continue;
    }
    const Metric m = ctx.metricAt(trace.point);
    const int v = nearestSurfacePoint(
      ctx, { trace.tet, trace.face, trace.point }, trace.point, m, spacing, snapped);
    if (v < 0)
    {
      continue;
    }
    MoveSite site(ctx, v);
    if (worstQualityCubed(ctx, v, site.ball, trace.point, m, kMinBallQualityCubed) <=
      kMinBallQualityCubed)
    {
      continue;
    }
    moveVertex(ctx, v, site.ball, trace.point, m);
    snapped[v] = 1;
    heavyTrace[v] = ray.weight > 0.0 ? 1 : 0;
    ctx.weight.resize(mesh.points.size(), 0.0);
    ctx.weight[v] = ray.weight;
    ++moved;
  }
  removeBetweenTraces(ctx, snapped, spacing);
  flipWallDiagonals(ctx, heavyTrace);
  return moved;
}

} // namespace metricalign
