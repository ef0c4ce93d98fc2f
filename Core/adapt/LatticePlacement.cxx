#include "adapt/LatticePlacement.h"

#include "adapt/CavityInsertion.h"
#include "adapt/LatticeWallTraces.h"
#include "adapt/MeshOptimization.h"
#include "adapt/PointPlacement.h"
#include "adapt/Predicates.h"
#include "adapt/PrincipalCurveStep.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>

namespace metricalign
{

OptimizationBands latticeOptimizationBands()
{
  // Keep the lattice: only repair what leaves [0.4, 2.5] or is really poor.
  OptimizationBands bands;
  bands.splitAbove = 2.0;
  bands.collapseBelow = 0.5;
  bands.maxCollapsedLength = 2.0;
  bands.swapBelow = 0.35;
  bands.smoothBelow = 0.4;
  bands.smoothMeanAbove = 2.0; // never: a mean-driven move would bend the lattice's right angles
  bands.lengthenShort = true;
  return bands;
}

OptimizationBands floodOptimizationBands()
{
  // Halfway bands, measured against the lattice's on curved and solution-derived metrics
  // (with the flood's 0.8-step clearance): polar-1 h0=0.001 third pass 84.8 -> 87.1% in band,
  // mean Q 0.632 -> 0.659, aligned 24.2 -> 24.0%; a Hessian metric on a twisted box 80.4 ->
  // 85.0%, 92k -> 64.5k tets for 51k predicted, longest edge 6.7 -> 3.9. The standard bands
  // (with mean-driven smoothing) reach 93% there but lose the alignment (9.8 -> 5.4%).
  const OptimizationBands lattice = latticeOptimizationBands();
  const OptimizationBands standard;
  auto halfway = [](double a, double b) { return 0.5 * (a + b); };
  OptimizationBands bands = lattice;
  bands.splitAbove = halfway(lattice.splitAbove, standard.splitAbove);
  bands.collapseBelow = halfway(lattice.collapseBelow, standard.collapseBelow);
  bands.maxCollapsedLength = halfway(lattice.maxCollapsedLength, standard.maxCollapsedLength);
  bands.swapBelow = halfway(lattice.swapBelow, standard.swapBelow);
  return bands;
}

namespace
{
/// Clearance of the point-local flood, in steps: candidates nearer an existing point are
/// refused. Wider than the front's (minPointDistance, 0.7): where fronts with different
/// carried frames meet, points 0.56-0.64 steps apart over-filled by 1.8x (Hessian metric on a
/// twisted box: 92k tets for 51k predicted; 75k with 0.8), and the collapses that thinned
/// them left edges of 6.7.
constexpr double kFloodClearanceSteps = 0.8;

/// Eigenvalue ratio under which two principal sizes count as one eigenspace when walking.
constexpr double kWalkTieRatio = 1.05;
/// Coarsest level of the multi-level insertion order: nodes whose lattice indices are all
/// multiples of 16 first, then of 8, 4, 2, then the rest.
constexpr int kCoarsestLevel = 16;
/// Amplitude of the deterministic jitter of lattice nodes, in lattice steps.
constexpr double kJitter = 0.002;
/// Shortest gap (steps) between a wall that a row meets at a right angle and the row's last
/// node: its wall cells then have edges normal to the wall of 0.7-1.7 steps (0.56-1.36 metric
/// units at the default spacing). Measured on cube-linear orthogonal pass 1 from 8^3-20^3 box
/// inputs: 0.5 gave 50.0-59.9% right-corner tets, 0.7 54.7-61.3%, for 0.4-1.4% of the band.
constexpr double kWallClearanceSteps = 0.7;
/// Gaps (steps) between a row's last node and its wall outside which the last two cells share
/// the span evenly: at spacing 0.8 a gap under 0.9 steps makes the normal edge short of the
/// band, over 1.25 the wall cell's diagonals long. Cube-linear h0=0.001 orthogonal pass 1 from
/// 8^3-20^3 boxes: 89.7-95.2% -> 91.7-95.6% in band, right-corner tets 54.3-63.2% ->
/// 54.8-62.4%; curved domains (annulus, ball, twist from 9^3-15^3 grids): 89.9 -> 90.4%.
/// (0.9, 1.1), (1.0, 1.25) and (0.9, 1.4) measured within 0.5% of it.
constexpr double kEvenGapBelow = 0.9;
constexpr double kEvenGapAbove = 1.25;

/// Deterministic pseudo-random number in [-1, 1) from lattice indices and an axis.
double latticeHash(const std::array<int, 3>& ix, int axis)
{
  unsigned h = static_cast<unsigned>(ix[0]) * 73856093u;
  h ^= static_cast<unsigned>(ix[1]) * 19349663u;
  h ^= static_cast<unsigned>(ix[2]) * 83492791u;
  h ^= static_cast<unsigned>(axis + 1) * 2654435761u;
  h *= 2654435761u;
  return static_cast<double>(h >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
}

/// Level of a node in the multi-level order (0 = coarsest).
int coarseness(const std::array<int, 3>& ix)
{
  int level = 0;
  for (int step = kCoarsestLevel; step > 1; step /= 2, ++level)
  {
    if (ix[0] % step == 0 && ix[1] % step == 0 && ix[2] % step == 0)
    {
      return level;
    }
  }
  return level;
}

/// A point of the curvilinear lattice: position, a tet near it, its principal directions
/// (carried along the walk, e[0] the smallest size) and its lattice parity.
struct LatticeNode
{
  Vec3 p;
  int tet = -1;
  int vertex = -1; ///< the last inserted vertex on its path (a live start for walks)
  std::array<Vec3, 3> e;
  int parity = 0;
};

/// Principal frame of m for a lattice seed (columns, e[0] the smallest size). Inside a tied
/// eigenspace the eigen-solver's basis is arbitrary, so it is replaced by a canonical one:
/// the coordinate axis most orthogonal to the distinct direction, projected on the tied plane,
/// and its cross product (rows then run parallel to axis-aligned boundaries where possible).
std::array<Vec3, 3> seedFrame(const Metric& m)
{
  const MetricEigen e = decompose(m);
  std::array<Vec3, 3> f{ { e.R.col(0), e.R.col(1), e.R.col(2) } };
  const bool tie01 = e.lambda[0] <= kWalkTieRatio * e.lambda[1];
  const bool tie12 = e.lambda[1] <= kWalkTieRatio * e.lambda[2];
  if (tie01 && tie12)
  {
    return { { Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ() } };
  }
  if (!tie01 && !tie12)
  {
    return f;
  }
  const int distinct = tie12 ? 0 : 2;
  const Vec3 n = f[distinct];
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(n[a]) < std::abs(n[axis]))
    {
      axis = a;
    }
  }
  const Vec3 c = Vec3::Unit(axis);
  const Vec3 u = (c - c.dot(n) * n).normalized();
  if (tie12)
  {
    f[1] = u;
    f[2] = n.cross(u);
  }
  else
  {
    f[0] = u;
    f[1] = n.cross(u);
  }
  return f;
}

/// Metric distance from p to the nearest boundary (or interface) face of tet t and its
/// neighbours (the plane of the face, in the metric m at p); +inf when there is none.
double boundaryClearance(const MutableTetMesh& mesh, const Vec3& p, const Metric& m, int t)
{
  double best = std::numeric_limits<double>::infinity();
  if (t < 0 || !mesh.alive(t))
  {
    return best;
  }
  const Mat3 Minv = m.matrix().inverse();
  std::array<int, 5> near{ { t, mesh.neighbours[t][0], mesh.neighbours[t][1], mesh.neighbours[t][2],
    mesh.neighbours[t][3] } };
  for (int u : near)
  {
    if (u < 0 || !mesh.alive(u))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (!mesh.isBoundaryFace(u, i))
      {
        continue;
      }
      const auto& v = mesh.tets[u];
      const Vec3& a = mesh.points[v[(i + 1) & 3]];
      const Vec3 n = (mesh.points[v[(i + 2) & 3]] - a).cross(mesh.points[v[(i + 3) & 3]] - a);
      const double q = n.dot(Minv * n);
      if (q > 0.0)
      {
        best = std::min(best, std::abs(n.dot(p - a)) / std::sqrt(q));
      }
    }
  }
  return best;
}

/// One step of `spacing` metric units along the integral curve of the principal direction
/// nearest node.e[axis] (PrincipalCurveStep.h); the other directions are carried to the new
/// point. False when the step leaves the domain.
bool curveStep(AdaptContext& ctx, const LatticeNode& from, int start, int axis, double sign,
  double spacing, LatticeNode& to)
{
  Vec3 d2;
  auto metricAt = [&ctx](const Vec3& p) { return ctx.metricAt(p); };
  if (!principalCurveStep(metricAt, from.p, sign * from.e[axis], spacing, kWalkTieRatio, to.p, d2))
  {
    return false;
  }
  to.tet = locatePoint(ctx.mesh, to.p, start);
  if (to.tet < 0)
  {
    return false;
  }
  const Metric m = ctx.metricAt(to.p);
  for (int k = 0; k < 3; ++k)
  {
    double h = 0.0;
    to.e[k] = k == axis ? Vec3(sign * principalDirectionNear(m, d2, kWalkTieRatio, h))
                        : principalDirectionNear(m, from.e[k], kWalkTieRatio, h);
  }
  to.parity = 1 - from.parity;
  return true;
}

} // namespace

namespace
{
/// The planned lattice of one seed: its nodes, each node's parent on its canonical path,
/// lattice distance and lattice indices, and the insertion order.
struct LatticePlan
{
  std::vector<LatticeNode> nodes;
  std::vector<int> parent;
  std::vector<int> steps;
  std::vector<std::array<int, 3>> index;
  std::vector<int> order;
  bool straight = true;       ///< the principal frame stays within kMaxSheetTurnDeg over the sheet
  std::vector<char> nearWall; ///< refused: a wall its row meets is nearer than the clearance
  /// Before insertion, per node: the tet containing it (-1 outside, -2 not located yet) and
  /// whether it clears the boundary faces near it by half a step (the walls' steps reuse them).
  std::vector<int> locatedTet;
  std::vector<char> clearOfBoundary;
};

/// Largest turn (deg) of the smallest-size direction over a seed's sheet for the lattice to
/// be grown (polar-1 turns by 45 deg, cube-linear by 0).
constexpr double kMaxSheetTurnDeg = 10.0;

/// True when all six lattice steps from the centroid of tet t stay inside the domain, so a
/// lattice seeded there can grow (a seed in a tet against the boundary, as the densest tet of
/// a mesh whose points are all on its surface often is, sees its flood die at once).
bool roomToGrow(AdaptContext& ctx, int t)
{
  MutableTetMesh& mesh = ctx.mesh;
  const Vec3 g = mesh.centroid(t);
  for (const Vec3& p : orthogonalPlacement(g, ctx.metricAt(g), ctx.options.orthogonalSpacing))
  {
    if (locatePoint(mesh, p, t) < 0)
    {
      return false;
    }
  }
  return true;
}

/// One seed tet per connected component: of the component's densest tets, the first with
/// room for the lattice's first steps (else the densest).
std::vector<int> seedTetsOf(AdaptContext& ctx)
{
  MutableTetMesh& mesh = ctx.mesh;
  constexpr std::size_t kSeedCandidates = 256;
  std::vector<int> component(mesh.tets.size(), -1);
  std::vector<int> seedTets;
  std::vector<std::pair<double, int>> byDensity;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (!mesh.alive(t) || component[t] >= 0)
    {
      continue;
    }
    const int c = static_cast<int>(seedTets.size());
    byDensity.clear();
    std::vector<int> stack{ t };
    component[t] = c;
    while (!stack.empty())
    {
      const int u = stack.back();
      stack.pop_back();
      double density = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        density += mesh.sqrtDet[mesh.tets[u][i]];
        const int n = mesh.neighbours[u][i];
        if (n >= 0 && component[n] < 0)
        {
          component[n] = c;
          stack.push_back(n);
        }
      }
      byDensity.push_back({ -density, u });
    }
    // Densest first, ties by tet id: deterministic.
    const std::size_t k = std::min(kSeedCandidates, byDensity.size());
    std::partial_sort(
      byDensity.begin(), byDensity.begin() + static_cast<std::ptrdiff_t>(k), byDensity.end());
    int best = byDensity.front().second;
    for (std::size_t i = 0; i < k; ++i)
    {
      if (roomToGrow(ctx, byDensity[i].second))
      {
        best = byDensity[i].second;
        break;
      }
    }
    seedTets.push_back(best);
  }
  return seedTets;
}

/// A live tet containing each point (closed; -1 if none), by one scan over the tets with the
/// points sorted by x (a walk cannot cross between components, and a domain may have many).
std::vector<int> containingTets(const MutableTetMesh& mesh, const std::vector<Vec3>& points)
{
  std::vector<std::pair<double, int>> byX;
  for (int k = 0; k < static_cast<int>(points.size()); ++k)
  {
    byX.push_back({ points[k][0], k });
  }
  std::sort(byX.begin(), byX.end());
  std::vector<int> found(points.size(), -1);
  std::size_t left = points.size();
  for (int t = 0; t < static_cast<int>(mesh.tets.size()) && left > 0; ++t)
  {
    if (!mesh.alive(t))
    {
      continue;
    }
    const auto& v = mesh.tets[t];
    const std::array<Vec3, 4> c{ { mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]],
      mesh.points[v[3]] } };
    double lo = c[0][0], hi = c[0][0];
    for (const Vec3& q : c)
    {
      lo = std::min(lo, q[0]);
      hi = std::max(hi, q[0]);
    }
    auto it = std::lower_bound(byX.begin(), byX.end(), std::make_pair(lo, -1));
    for (; it != byX.end() && it->first <= hi; ++it)
    {
      const int k = it->second;
      bool inside = found[k] < 0;
      for (int i = 0; i < 4 && inside; ++i)
      {
        std::array<Vec3, 4> q = c;
        q[i] = points[k];
        inside = orient3dSign(q[0], q[1], q[2], q[3]) >= 0;
      }
      if (inside)
      {
        found[k] = t;
        --left;
      }
    }
  }
  return found;
}

/// The seed tets of a lattice: those containing the first lattice's seeds when there was one
/// (a second fill), else seedTetsOf, whose centroids become the seeds (ctx.latticeSeeds, one
/// per returned tet).
std::vector<int> latticeSeedTets(AdaptContext& ctx)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> tets = containingTets(mesh, ctx.latticeSeeds);
  if (!tets.empty() && std::find(tets.begin(), tets.end(), -1) == tets.end())
  {
    return tets;
  }
  tets = seedTetsOf(ctx);
  ctx.latticeSeeds.clear();
  for (int t : tets)
  {
    ctx.latticeSeeds.push_back(mesh.centroid(t));
  }
  return tets;
}

/// Principal frames carried by the flood's points (indexed by vertex id; empty: none yet).
using FloodFrames = std::vector<std::array<Vec3, 3>>;

/// Frame of vertex v for the flood: its carried frame, or the seed frame of its metric.
std::array<Vec3, 3>& floodFrameOf(AdaptContext& ctx, FloodFrames& frames, int v)
{
  if (static_cast<std::size_t>(v) >= frames.size())
  {
    frames.resize(ctx.mesh.points.size());
  }
  if (frames[v][0].squaredNorm() == 0.0)
  {
    frames[v] = seedFrame(ctx.mesh.metrics[v]);
  }
  return frames[v];
}

/// Breadth-first lattice flood: each queued point, while it is alive, offers its six steps
/// (curveStep along the frame it carries) to `tryCandidate(v, node)`, which returns the
/// vertex it inserted (or -1) and queues it; the new point carries the stepped frame. Each
/// point stepping along its own eigenvectors instead made neighbours step along unrelated
/// axes wherever two sizes are (nearly) tied (polar-1's tangential and axial sizes are
/// equal): the flood then over-filled and lost the lattice's right angles.
template <class TryCandidate>
void floodFrom(AdaptContext& ctx, std::deque<int>& front, double spacing, FloodFrames& frames,
  TryCandidate tryCandidate)
{
  MutableTetMesh& mesh = ctx.mesh;
  while (!front.empty() && !ctx.atVertexCap())
  {
    const int v = front.front();
    front.pop_front();
    if (mesh.vertexTet[v] < 0)
    {
      continue;
    }
    LatticeNode from;
    from.p = mesh.points[v];
    from.e = floodFrameOf(ctx, frames, v);
    for (int k = 0; k < 6; ++k)
    {
      ctx.poll();
      if (mesh.vertexTet[v] < 0)
      {
        break;
      }
      LatticeNode to;
      if (!curveStep(ctx, from, mesh.vertexTet[v], k / 2, k % 2 == 0 ? 1.0 : -1.0, spacing, to))
      {
        continue;
      }
      const int pv = tryCandidate(v, to);
      if (pv >= 0)
      {
        floodFrameOf(ctx, frames, pv) = to.e;
      }
    }
  }
}

/// Re-seeds where the lattice did not reach (a flood can die against the boundary or be cut
/// off by a narrow passage): the centroid of a tet with an edge longer than 4 and no vertex on
/// the lattice (`parity[v] >= 0`), if it is clear of every point by two metric units, is
/// inserted (weight `heavy`, parity 0), queued on `front` and `flood()` run from it. A long tet
/// with a lattice vertex is a
/// gap the lattice reached but could not fill (the coarse input's removal leaves such tets
/// when the input is as fine as the lattice): a second lattice there would collide with the
/// first (a 20^3 input at h = 0.05 made 2x the points, 54% of edges in band), so it is left
/// to the optimisation's splits like smaller gaps. Tets are scanned in index order
/// (deterministic). Returns the number of seeds inserted.
template <class Flood>
std::size_t reseedUnreached(AdaptContext& ctx, double heavy, std::vector<signed char>& parity,
  std::deque<int>& front, Flood flood)
{
  MutableTetMesh& mesh = ctx.mesh;
  auto onLattice = [&](int v)
  { return static_cast<std::size_t>(v) < parity.size() && parity[v] >= 0; };
  std::size_t inserted = 0;
  for (int round = 0; round < 50 && !ctx.atVertexCap(); ++round)
  {
    std::size_t seeded = 0;
    const int nt = static_cast<int>(mesh.tets.size());
    for (int t = 0; t < nt; ++t)
    {
      ctx.poll();
      if (!mesh.alive(t))
      {
        continue;
      }
      const auto& v = mesh.tets[t];
      double longest = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          longest = std::max(longest, ctx.edgeLength(v[i], v[j]));
        }
      }
      if (longest <= 4.0 || std::any_of(v.begin(), v.end(), onLattice))
      {
        continue;
      }
      const Vec3 g = mesh.centroid(t);
      int pv = -1;
      if (insertPoint(ctx, g, t, 2.0, &pv, nullptr, heavy) == InsertStatus::Inserted)
      {
        ++inserted;
        ++seeded;
        parity.resize(mesh.points.size(), -1);
        parity[pv] = 0;
        front.push_back(pv);
        flood();
      }
    }
    if (seeded == 0)
    {
      break;
    }
  }
  return inserted;
}

/// The point-local flood (each point proposes its six steps along the principal directions
/// nearest the frame it carried from its parent), for metrics whose frame turns over the
/// seed's sheet.
std::size_t placeFlood(AdaptContext& ctx, const std::vector<int>& seedTets)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::deque<int> front;
  for (std::size_t k = 0; k < seedTets.size(); ++k)
  {
    int pv = -1;
    if (insertPoint(ctx, ctx.latticeSeeds[k], seedTets[k], 0.0, &pv) == InsertStatus::Inserted)
    {
      front.push_back(pv);
    }
  }
  ctx.stats.pointLocalFlood = true;
  const double s = ctx.options.orthogonalSpacing;
  const double minDist = std::max(ctx.options.minPointDistance, kFloodClearanceSteps) * s;
  // Lattice parity: points an even number of steps from their seed are "heavy".
  const double heavy = ctx.options.orthogonalWeight * s * s;
  std::vector<signed char> parity(mesh.points.size(), -1);
  for (int v : front)
  {
    parity.resize(mesh.points.size(), -1);
    parity[v] = 0;
    ctx.weight.resize(mesh.points.size(), 0.0);
    ctx.weight[v] = heavy;
  }
  std::size_t inserted = 0;
  FloodFrames frames;
  auto flood = [&]()
  {
    floodFrom(ctx, front, s, frames,
      [&](int v, const LatticeNode& node)
      {
        int pv = -1;
        const int par = parity[v] == 0 ? 1 : 0;
        const int start = node.tet >= 0 && mesh.alive(node.tet) ? node.tet : mesh.vertexTet[v];
        const InsertStatus st =
          insertPoint(ctx, node.p, start, minDist, &pv, nullptr, par == 0 ? heavy : 0.0);
        countInsertStatus(ctx.stats, st);
        if (st == InsertStatus::Inserted)
        {
          ctx.reportPlacedPoints(++inserted);
          parity.resize(mesh.points.size(), -1);
          parity[pv] = static_cast<signed char>(par);
          front.push_back(pv);
          return pv;
        }
        return -1;
      });
  };
  flood();
  inserted += reseedUnreached(ctx, heavy, parity, front, flood);
  return inserted;
}

} // namespace

LatticeFill placeLattice(AdaptContext& ctx)
{
  struct LatticeCavities
  {
    AdaptContext& ctx;
    explicit LatticeCavities(AdaptContext& c)
      : ctx(c)
    {
      ctx.latticeCavities = true;
    }
    ~LatticeCavities() { ctx.latticeCavities = false; }
    LatticeCavities(const LatticeCavities&) = delete;
    LatticeCavities& operator=(const LatticeCavities&) = delete;
  } latticeCavities(ctx);
  MutableTetMesh& mesh = ctx.mesh;
  // One seed per connected component, so that each component grows one consistent lattice
  // (seeds at every boundary point would grow lattices at incommensurate offsets that
  // collide). The seed is the centroid of the component's tet of densest metric, so the
  // lattice is regular where the metric asks for most points.
  const std::vector<int> seedTets = latticeSeedTets(ctx);
  std::deque<int> front;
  const double s = ctx.options.orthogonalSpacing;
  const double minDist = ctx.options.minPointDistance * s;
  // Lattice parity: points an even number of steps from their seed are "heavy".
  const double heavy = ctx.options.orthogonalWeight * s * s;
  std::vector<signed char> parity;
  std::size_t inserted = 0;
  int lastTet = -1;
  auto liveStart = [&](const LatticeNode& n)
  {
    if (n.tet >= 0 && n.tet < static_cast<int>(mesh.tets.size()) && mesh.alive(n.tet))
    {
      return n.tet;
    }
    if (n.vertex >= 0 && mesh.vertexTet[n.vertex] >= 0)
    {
      return mesh.vertexTet[n.vertex];
    }
    return lastTet;
  };
  auto tryInsert = [&](LatticeNode& n)
  {
    ctx.poll();
    int pv = -1;
    const double w = n.parity == 0 ? heavy : 0.0;
    InsertStatus st = insertPoint(ctx, n.p, liveStart(n), minDist, &pv, nullptr, w);
    // Lattice points often lie exactly on the plane of a face of the tet that contains them
    // (every node of a row is coplanar with the faces the row already made), and a cavity
    // boundary through the point is not star-shaped: nudge by 1% of a step, off every lattice
    // plane, and try again.
    for (int k = 0; k < 2 && st == InsertStatus::Failed; ++k)
    {
      Vec3 nudge = Vec3::Zero();
      const Metric m = ctx.metricAt(n.p);
      const Vec3 mix(0.31, 0.53, 0.79);
      for (int a = 0; a < 3; ++a)
      {
        const double q = n.e[a].dot(m.matrix() * n.e[a]);
        nudge +=
          (k == 0 ? 1.0 : -1.0) * 0.01 * s * mix[a] / std::sqrt(std::max(q, 1e-300)) * n.e[a];
      }
      st = insertPoint(ctx, n.p + nudge, liveStart(n), minDist, &pv, nullptr, w);
    }
    countInsertStatus(ctx.stats, st);
    if (st == InsertStatus::Inserted)
    {
      ctx.reportPlacedPoints(++inserted);
      parity.resize(mesh.points.size(), -1);
      parity[pv] = static_cast<signed char>(n.parity);
      front.push_back(pv);
      n.vertex = pv;
      n.tet = lastTet = mesh.vertexTet[pv];
    }
    return st;
  };
  // Any valid tet will do between the lattice's levels: the finer levels' cavities re-mesh
  // what a collapse damages.
  auto removeTransients = [&]() { removeCoarseInputPoints(ctx, 0.0, 3); };
  // The lattice of a seed: a sheet through it (rows along the integral curves of e1, each
  // extended along e2), then fibres from every sheet node along the integral curves of e0
  // (the smallest size). Every node has one canonical path from the seed, so rows cannot
  // drift against each other and the dense direction is followed exactly. The nodes are
  // inserted in order of lattice distance from the seed (a growing 3-D block: a flat sheet
  // of points alone is a degenerate Delaunay configuration), each from its parent's tet.
  auto planLattice = [&](int seedTet, const Vec3& seedPoint)
  {
    LatticePlan plan;
    LatticeNode seed;
    seed.tet = lastTet = seedTet;
    seed.p = seedPoint;
    seed.e = seedFrame(ctx.metricAt(seed.p));
    const std::size_t cap = ctx.verticesLeft();
    std::vector<LatticeNode>& nodes = plan.nodes;
    std::vector<int>& parent = plan.parent;
    std::vector<int>& steps = plan.steps;
    std::vector<std::array<int, 3>>& index = plan.index;
    nodes.push_back(seed);
    parent.push_back(-1);
    steps.push_back(0);
    index.push_back({ { 0, 0, 0 } });
    // Walks from node `from` along +-axis, appending the nodes reached.
    auto walk = [&](int from, int axis)
    {
      for (double sign : { 1.0, -1.0 })
      {
        int cur = from;
        LatticeNode next;
        while (
          nodes.size() < cap && curveStep(ctx, nodes[cur], nodes[cur].tet, axis, sign, s, next))
        {
          nodes.push_back(next);
          parent.push_back(cur);
          steps.push_back(steps[cur] + 1);
          std::array<int, 3> ix = index[cur];
          ix[axis] += sign > 0 ? 1 : -1;
          index.push_back(ix);
          cur = static_cast<int>(nodes.size()) - 1;
        }
      }
    };
    walk(0, 1);
    const std::size_t row = nodes.size();
    for (std::size_t n = 0; n < row; ++n)
    {
      walk(static_cast<int>(n), 2);
    }
    const std::size_t sheet = nodes.size();
    const double minCos = std::cos(kMaxSheetTurnDeg * 3.14159265358979323846 / 180.0);
    for (std::size_t n = 0; n < sheet; ++n)
    {
      if (std::abs(nodes[n].e[0].dot(seed.e[0])) < minCos)
      {
        plan.straight = false;
        return plan;
      }
    }
    for (std::size_t n = 0; n < sheet; ++n)
    {
      walk(static_cast<int>(n), 0);
    }
    std::vector<int>& order = plan.order;
    order.resize(nodes.size());
    for (std::size_t n = 0; n < order.size(); ++n)
    {
      order[n] = static_cast<int>(n);
    }
    // Multi-level order (coarse sub-lattices first, each level by lattice distance from the
    // seed): every cavity then stays local. Inserted in plain lattice-distance order, a highly
    // anisotropic lattice leaves Kuhn-split and cross-cell tets (at 20:1, 35% right-corner
    // interior tets instead of 66%).
    std::stable_sort(order.begin(), order.end(),
      [&](int x, int y)
      {
        const int cx = coarseness(index[x]), cy = coarseness(index[y]);
        return cx != cy ? cx < cy : steps[x] < steps[y];
      });
    return plan;
  };
  // The last nodes before a wall, one ray per missing lattice neighbour (LatticeWallTraces.h),
  // with the node (and its predecessor on the other side, -1 if none) each starts from.
  struct NodeRay
  {
    LatticeRay ray;
    int node = -1;
    int before = -1;
  };
  auto wallRays = [&](LatticePlan& plan)
  {
    const std::vector<LatticeNode>& nodes = plan.nodes;
    auto key = [](const std::array<int, 3>& ix)
    {
      auto part = [](int i) { return static_cast<std::uint64_t>(i + (1 << 20)) & 0x1fffffu; };
      return (part(ix[0]) << 42) | (part(ix[1]) << 21) | part(ix[2]);
    };
    std::vector<char> kept(nodes.size(), 0);
    std::unordered_map<std::uint64_t, int> byIndex;
    for (std::size_t n = 0; n < nodes.size(); ++n)
    {
      const LatticeNode& node = nodes[n];
      if (plan.locatedTet[n] == -2)
      {
        const int at = locatePoint(mesh, node.p, liveStart(node));
        plan.locatedTet[n] = at;
        plan.clearOfBoundary[n] =
          at >= 0 && boundaryClearance(mesh, node.p, ctx.metricAt(node.p), at) >= 0.5 * s;
      }
      kept[n] = !plan.nearWall[n] && plan.clearOfBoundary[n];
      byIndex.emplace(key(plan.index[n]), static_cast<int>(n));
    }
    auto keptAt = [&](const std::array<int, 3>& ix)
    {
      const auto it = byIndex.find(key(ix));
      return it != byIndex.end() && kept[it->second] ? it->second : -1;
    };
    std::vector<NodeRay> rays;
    for (std::size_t n = 0; n < nodes.size(); ++n)
    {
      for (int k = 0; k < 6 && kept[n]; ++k)
      {
        const int sign = k % 2 == 0 ? 1 : -1;
        std::array<int, 3> ix = plan.index[n];
        ix[k / 2] += sign;
        if (keptAt(ix) >= 0)
        {
          continue;
        }
        NodeRay r;
        r.node = static_cast<int>(n);
        ix[k / 2] -= 2 * sign;
        r.before = keptAt(ix);
        r.ray.from = nodes[n].p;
        r.ray.direction = sign * nodes[n].e[k / 2].normalized();
        r.ray.tet = plan.locatedTet[n];
        r.ray.weight = nodes[n].parity == 1 ? heavy : 0.0;
        if (r.ray.tet >= 0)
        {
          rays.push_back(r);
        }
      }
    }
    return rays;
  };
  // A node whose row meets a wall (at a right angle, LatticeWallTraces.h) nearer than the
  // clearance is refused; its predecessor becomes the row's last node, and so on.
  auto refuseNodesNearWalls = [&](LatticePlan& plan)
  {
    for (int round = 0; round < 4; ++round)
    {
      bool changed = false;
      for (const NodeRay& r : wallRays(plan))
      {
        const WallTrace trace = traceOnWall(ctx, r.ray, s);
        if (trace.found && trace.steps < kWallClearanceSteps)
        {
          plan.nearWall[r.node] = 1;
          changed = true;
        }
      }
      if (!changed)
      {
        break;
      }
    }
  };
  // A wall cell thinner or thicker than the band allows for its edges (gap outside
  // [kEvenGapBelow, kEvenGapAbove] steps) shares the span with the cell before it: the row's
  // last node moves to halfway between its predecessor and the wall.
  auto evenLastCells = [&](LatticePlan& plan)
  {
    std::vector<Vec3> shift(plan.nodes.size(), Vec3::Zero());
    for (const NodeRay& r : wallRays(plan))
    {
      const WallTrace trace = traceOnWall(ctx, r.ray, s);
      if (r.before >= 0 && trace.found &&
        (trace.steps < kEvenGapBelow || trace.steps > kEvenGapAbove))
      {
        const Vec3 step = plan.nodes[r.node].p - plan.nodes[r.before].p;
        shift[r.node] += (0.5 * (1.0 + trace.steps) - 1.0) * step;
      }
    }
    for (std::size_t n = 0; n < plan.nodes.size(); ++n)
    {
      if (shift[n] != Vec3::Zero())
      {
        plan.nodes[n].p += shift[n];
        plan.locatedTet[n] = -2;
      }
    }
  };
  auto snapWalls = [&](LatticePlan& plan)
  {
    plan.nearWall.assign(plan.nodes.size(), 0);
    plan.locatedTet.assign(plan.nodes.size(), -2);
    plan.clearOfBoundary.assign(plan.nodes.size(), 0);
    // The refusal and the even last cells stand without the traces too: they keep the wall
    // cells' edges in band.
    refuseNodesNearWalls(plan);
    evenLastCells(plan);
    if (!ctx.options.wallTraces)
    {
      return;
    }
    std::vector<LatticeRay> rays;
    for (const NodeRay& r : wallRays(plan))
    {
      rays.push_back(r.ray);
    }
    ctx.stats.wallTraces += snapSurfaceToWallTraces(ctx, rays, s);
  };
  auto insertPlan = [&](LatticePlan& plan)
  {
    std::vector<LatticeNode>& nodes = plan.nodes;
    const std::vector<int>& parent = plan.parent;
    const std::vector<std::array<int, 3>>& index = plan.index;
    const std::vector<int>& order = plan.order;
    std::vector<int> failed;
    auto insertNode = [&](int n, bool jitter)
    {
      LatticeNode& node = nodes[n];
      const int up = parent[n];
      if (up >= 0 && nodes[up].vertex >= 0 && mesh.vertexTet[nodes[up].vertex] >= 0)
      {
        node.tet = mesh.vertexTet[nodes[up].vertex];
      }
      // A tiny deterministic jitter puts the lattice in general position: exactly coplanar
      // lattice points make the collapses that remove the coarse input points flat.
      const Metric m = ctx.metricAt(node.p);
      for (int a = 0; a < 3 && jitter; ++a)
      {
        const double q = node.e[a].dot(m.matrix() * node.e[a]);
        node.p +=
          kJitter * s * latticeHash(index[n], a) / std::sqrt(std::max(q, 1e-300)) * node.e[a];
      }
      // A node closer to the boundary than half a step would only make flat tets against it
      // (the boundary surface is not on the lattice).
      const int at = locatePoint(mesh, node.p, liveStart(node));
      if (plan.nearWall[n] || (at >= 0 && boundaryClearance(mesh, node.p, m, at) < 0.5 * s))
      {
        countInsertStatus(ctx.stats, InsertStatus::TooClose);
        return InsertStatus::TooClose;
      }
      node.tet = at >= 0 ? at : node.tet;
      return tryInsert(node);
    };
    snapWalls(plan);
    int level = order.empty() ? 0 : coarseness(index[order.front()]);
    for (int n : order)
    {
      if (ctx.atVertexCap())
      {
        break;
      }
      if (coarseness(index[n]) != level)
      {
        // The coarse input's remaining interior points are removed once a coarser level of
        // the lattice is in (it gives their collapses somewhere to go); the damage a collapse
        // does is re-triangulated by the finer levels' cavities. After the last level it
        // would stay.
        level = coarseness(index[n]);
        removeTransients();
      }
      if (insertNode(n, true) == InsertStatus::Failed)
      {
        failed.push_back(n);
      }
    }
    for (int n : failed)
    {
      if (!ctx.atVertexCap())
      {
        insertNode(n, false);
      }
    }
  };
  // Plan every component's lattice first: where the principal frame turns over a sheet
  // (curved layers), the Delaunay test in the new point's own metric does not split the
  // curvilinear cells into right-corner tets (measured on polar-1: fewer aligned edges and
  // more edges out of band than the point-local flood), so such metrics keep the flood.
  std::vector<LatticePlan> plans;
  for (std::size_t k = 0; k < seedTets.size(); ++k)
  {
    plans.push_back(planLattice(seedTets[k], ctx.latticeSeeds[k]));
    if (!plans.back().straight)
    {
      return { placeFlood(ctx, seedTets), 0.0 };
    }
  }
  for (LatticePlan& plan : plans)
  {
    insertPlan(plan);
  }
  const double far = farEdgeShare(
    ctx, [&](int v) { return static_cast<std::size_t>(v) < parity.size() && parity[v] >= 0; });
  if (far > kMaxOwnFarEdgeShare)
  {
    return { inserted, far };
  }
  // Re-seed where the lattice did not reach: the point-local flood from there.
  FloodFrames frames;
  auto flood = [&]()
  {
    floodFrom(ctx, front, ctx.options.orthogonalSpacing, frames,
      [&](int v, const LatticeNode& step)
      {
        LatticeNode node = step;
        if (node.tet < 0 || !mesh.alive(node.tet))
        {
          node.tet = mesh.vertexTet[v];
        }
        node.parity = parity[v] == 0 ? 1 : 0;
        return tryInsert(node) == InsertStatus::Inserted ? node.vertex : -1;
      });
  };
  front.clear();
  inserted += reseedUnreached(ctx, heavy, parity, front, flood);
  return { inserted, 0.0 };
}
} // namespace metricalign
