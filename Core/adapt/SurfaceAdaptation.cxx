#include "adapt/SurfaceAdaptation.h"

#include "adapt/EdgeCollapse.h"
#include "adapt/EdgeSplit.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace metricalign
{

namespace
{
/// Calls fn(t, i, f) for each boundary face (tet t's tagged face i, vertices f).
template <class Fn>
void forEachBoundaryFace(const MutableTetMesh& mesh, Fn fn)
{
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (mesh.tets[t][0] < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.faceTag[t][i] < 0)
      {
        continue;
      }
      std::array<int, 3> f{};
      int k = 0;
      for (int j = 0; j < 4; ++j)
      {
        if (j != i)
        {
          f[k++] = mesh.tets[t][j];
        }
      }
      fn(static_cast<int>(t), i, f);
    }
  }
}

/// Mean over a triangle of exp(y), y interpolated linearly from its corner values: the area
/// density of a log-Euclidean interpolated metric, whose corners may differ by orders of
/// magnitude (an arithmetic mean of the corners then overestimates by as much). Sampled on a
/// barycentric grid.
double meanOfInterpolatedExp(const std::array<double, 3>& y)
{
  constexpr int n = 6;
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; i + j <= n; ++j)
    {
      const int k = n - i - j;
      sum += std::exp((i * y[0] + j * y[1] + k * y[2]) / n);
      ++count;
    }
  }
  return sum / count;
}

/// Boundary edges are split above sqrt 2 and collapsed below 1/sqrt 2 (metric length).
constexpr double kLongEdge = 1.4142135623730951;
constexpr double kShortEdge = 0.7071067811865476;

/// Once the splits have made this many points per predicted surface point, each further split
/// pass follows a collapse pass. Midpoint splits refine isotropically: where the metric is much
/// finer across the surface than along it (a 10^4:1 slab over a coarse input), splitting two
/// long edges of a triangle leaves a short edge between their midpoints, and the splits alone
/// made 10x the predicted points before the budget stopped them (the slab's surface then had
/// 2.8x its points, 72% of its edges in band, and the volume stages spent 20 s removing them).
/// Collapsing from the first pass on changed the volume's results on ordinary inputs (hex
/// regions, orthogonal: median orthogonality 10.8 -> 24.8 deg); from 2x they are untouched.
constexpr double kCollapsesFromSplitsPerPredicted = 2.0;

/// Quality floor of the surface collapses' new tets, unless a's ball has worse already.
constexpr double kSurfaceCollapseFloor = 1e-3;
/// The lowest floor: the new tets stay well clear of flat.
constexpr double kSurfaceCollapseLowestFloor = 1e-6;

/// Collapses surface edge (a, b) onto b when no new tet falls below the floor or below the
/// worst tet of a's ball, whichever is lower. The tets behind the surface are the coarse
/// input's, cut by the splits into fans that are needles in the metric. Where a layer meets a
/// wall a fixed floor of 1e-3 refused most collapses (cube-linear interpolated from the CLI's
/// 10^3 box: 6964 of 20274 short edges collapsed in the first pass) and left a fifth of the
/// boundary edges below 0.5 (5012 of 24.5k), which the placement then ran into and the first
/// optimisation cycle re-made (59k changes).
bool collapseSurfaceEdge(AdaptContext& ctx, int a, int b, double maxLength)
{
  if (!collapseAllowedByBoundary(ctx, a, b))
  {
    return false;
  }
  std::vector<int> ballA;
  ctx.mesh.ball(a, ballA);
  double floor = kSurfaceCollapseFloor;
  for (int t : ballA)
  {
    floor = std::min(floor, ctx.tetQuality(t));
  }
  return collapseEdge(ctx, a, b, std::max(kSurfaceCollapseLowestFloor, floor), maxLength, ballA);
}
} // namespace

void boundaryEdges(const MutableTetMesh& mesh, std::vector<std::array<int, 2>>& out)
{
  out.clear();
  forEachBoundaryFace(mesh,
    [&](int, int, const std::array<int, 3>& f)
    {
      for (int e = 0; e < 3; ++e)
      {
        out.push_back({ { std::min(f[e], f[(e + 1) % 3]), std::max(f[e], f[(e + 1) % 3]) } });
      }
    });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

double predictSurfaceVertexCount(const MutableTetMesh& mesh)
{
  double area = 0.0;
  forEachBoundaryFace(mesh,
    [&](int t, int i, const std::array<int, 3>& f)
    {
      const Vec3 u = mesh.points[f[1]] - mesh.points[f[0]];
      const Vec3 v = mesh.points[f[2]] - mesh.points[f[0]];
      // An interface face is seen from both sides: half from each.
      const double weight = mesh.neighbours[t][i] >= 0 ? 0.5 : 1.0;
      std::array<double, 3> logArea{};
      for (int c = 0; c < 3; ++c)
      {
        const Mat3 M = mesh.metrics[f[c]].matrix();
        const double uu = u.dot(M * u), uv = u.dot(M * v), vv = v.dot(M * v);
        logArea[c] = std::log(std::max(1e-300, 0.5 * std::sqrt(std::max(0.0, uu * vv - uv * uv))));
      }
      area += weight * meanOfInterpolatedExp(logArea);
    });
  const double unitTriangle = std::sqrt(3.0) / 4.0;
  return 0.5 * area / unitTriangle;
}

namespace
{
/// One pass of collapses along the surface over the boundary edges shorter than 1/sqrt 2,
/// shortest first; returns how many were done. `edges` is scratch.
std::size_t collapseShortBoundaryEdges(AdaptContext& ctx, std::vector<std::array<int, 2>>& edges)
{
  MutableTetMesh& mesh = ctx.mesh;
  boundaryEdges(mesh, edges);
  std::vector<std::pair<double, std::array<int, 2>>> todo;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    if (l < kShortEdge)
    {
      todo.push_back({ l, e });
    }
  }
  std::sort(todo.begin(), todo.end());
  std::size_t done = 0;
  for (const auto& [l, e] : todo)
  {
    ctx.poll();
    (void)l;
    if (mesh.vertexTet[e[0]] < 0 || mesh.vertexTet[e[1]] < 0)
    {
      continue;
    }
    if (collapseSurfaceEdge(ctx, e[0], e[1], kLongEdge) ||
      collapseSurfaceEdge(ctx, e[1], e[0], kLongEdge))
    {
      ++done;
    }
  }
  return done;
}
} // namespace

void adaptSurface(AdaptContext& ctx)
{
  if (ctx.options.keepInputBoundary)
  {
    return;
  }
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::array<int, 2>> edges;
  const double predicted = predictSurfaceVertexCount(mesh);
  const std::size_t budget = mesh.points.size() +
    static_cast<std::size_t>(std::max(1000.0, ctx.options.surfaceVertexCapFactor * predicted));
  const std::size_t startPoints = mesh.points.size();
  for (int pass = 0; pass < 60; ++pass)
  {
    if (pass > 0 &&
      static_cast<double>(mesh.points.size() - startPoints) >
        kCollapsesFromSplitsPerPredicted * predicted)
    {
      collapseShortBoundaryEdges(ctx, edges);
    }
    boundaryEdges(mesh, edges);
    std::vector<std::pair<double, std::array<int, 2>>> todo;
    for (const auto& e : edges)
    {
      const double l = ctx.edgeLength(e[0], e[1]);
      if (l > kLongEdge)
      {
        todo.push_back({ -l, e });
      }
    }
    if (todo.empty() || ctx.atVertexCap())
    {
      break;
    }
    std::sort(todo.begin(), todo.end());
    std::size_t done = 0;
    for (const auto& [negL, e] : todo)
    {
      ctx.poll();
      (void)negL;
      if (mesh.points.size() >= budget)
      {
        std::ostringstream o;
        o.precision(3);
        // The points the splits added (mesh.points also counts the input's volume points).
        o << "boundary surface: the splits stopped after adding "
          << mesh.points.size() - startPoints << " points (the metric asks for about " << predicted
          << " on the surface): it is much finer across the surface than the input's "
             "triangulation can follow; the surface is left coarser than the metric";
        ctx.stats.surfaceBudgetMessage = o.str();
        break;
      }
      done += splitEdge(ctx, e[0], e[1], 0.0) >= 0 ? 1 : 0;
    }
    if (done == 0 || !ctx.stats.surfaceBudgetMessage.empty())
    {
      break;
    }
  }
  for (int pass = 0; pass < 10; ++pass)
  {
    if (collapseShortBoundaryEdges(ctx, edges) == 0)
    {
      break;
    }
  }
}

} // namespace metricalign
