#include "adapt/MeshAdapter.h"

#include "adapt/AdaptContext.h"
#include "adapt/BoundaryModel.h"
#include "adapt/InputConformity.h"
#include "adapt/LocalReconnection.h"
#include "adapt/MeshOptimization.h"
#include "adapt/MutableTetMesh.h"
#include "adapt/Predicates.h"
#include "adapt/SpatialOrder.h"
#include "adapt/SurfaceAdaptation.h"
#include "adapt/VolumePlacement.h"
#include "adapt/WorstTetRepair.h"
#include "common/ApproximateCount.h"
#include "mesh/TetMesh.h"
#include "metric/MetricBounds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace metricalign
{

namespace
{
using Clock = std::chrono::steady_clock;

class StageTimer
{
public:
  StageTimer(AdaptContext& c, ProgressObserver& p)
    : ctx(c)
    , progress(p)
  {
  }
  /// Starts stage `name` at overall `fraction`; `until` (if later) is where the next stage
  /// starts, for reports from within this one (AdaptContext::reportStageShare).
  void begin(const char* name, double fraction, double until = 0.0)
  {
    end();
    ctx.stage = name;
    ctx.stageFrom = fraction;
    ctx.stageTo = std::max(fraction, until);
    current = name;
    start = Clock::now();
    progress.progress(fraction, name);
    if (progress.shouldAbort())
    {
      throw AbortedError{ name };
    }
  }
  void end()
  {
    if (!current.empty())
    {
      ctx.stats.stageSeconds.push_back(
        { current, std::chrono::duration<double>(Clock::now() - start).count() });
      current.clear();
    }
  }

private:
  AdaptContext& ctx;
  ProgressObserver& progress;
  std::string current;
  Clock::time_point start;
};

/// Tets below this quality still there after the first cycles lose an interior vertex
/// (removeSliverVertices): the other operators are length-bounded and can leave a cluster of
/// flat tets for good (cube-linear h0=0.001 from a 10^3 box through the CLI: 145 tets below
/// 0.01 after 10 cycles, min Q 0.0005; with the removal 0 and 0.57). Earlier cycles of a
/// re-placed mesh would take vertices the lattice needs (its transient slivers are repaired by
/// the swaps); a kept input's slivers are persistent by definition, so there it runs at once.
constexpr double kSliverQuality = 0.05;
/// Meshes from this size on are renumbered along a space-filling curve before optimisation
/// (SpatialOrder.h). Uniform h = 0.02 from the 10^3 box (1.13M tets): optimisation 55 -> 40 s,
/// total 67 -> 51 CPU-s; at 0.34M tets no gain.
constexpr std::size_t kSpatialOrderMinTets = 500000;
constexpr int kSliverRemovalFromCycle = 2;
/// Tets per vertex of a unit mesh: the vertex cap is a multiple of predictedTets / this (plus
/// the surface's predicted points).
constexpr double kTetsPerVertex = 5.0;
/// Highest vertex cap: vertex ids are int, and dead ids are not reused within a run. A metric
/// scaled by 10^12 at two points predicted ~10^20 vertices, whose conversion overflowed and
/// left the cap at the input's own vertex count.
constexpr std::size_t kMaxVertexCount =
  static_cast<std::size_t>(std::numeric_limits<int>::max() / 2);
/// Peak memory per output tet of a whole run, with a margin: 10M-tet outputs peaked at 277-283
/// B/tet (uniform metric, standard placement), polar-1's orthogonal first pass at 775 B/tet of
/// only 51k tets (fixed costs). Against the memory budget.
constexpr double kPeakBytesPerTet = 320.0;

/// Why a predicted output of `predictedTets` cannot fit in `budgetBytes` ("" when it fits or
/// no budget is set).
std::string memoryShortfall(double predictedTets, double budgetBytes)
{
  if (!(budgetBytes > 0.0) || predictedTets * kPeakBytesPerTet <= budgetBytes)
  {
    return {};
  }
  std::ostringstream o;
  o.precision(3);
  o << "would need about " << predictedTets * kPeakBytesPerTet / 1e9 << " GB at "
    << kPeakBytesPerTet << " B per tet, more than the " << budgetBytes / 1e9
    << " GB of memory available";
  return o.str();
}

/// The refusal of a predicted output: above the limit without allowLargeOutput, or beyond the
/// memory budget in any case ("" when accepted).
std::string refusalOfPrediction(double predictedTets, const AdaptOptions& options)
{
  const std::string shortfall = memoryShortfall(predictedTets, options.memoryBudgetBytes);
  const bool aboveLimit = predictedTets > options.maxPredictedTets && !options.allowLargeOutput;
  if (!aboveLimit && shortfall.empty())
  {
    return {};
  }
  std::ostringstream o;
  o << "adaptMesh: the metric asks for about " << approximateCount(predictedTets) << " tets, ";
  if (aboveLimit)
  {
    o << "above the limit of " << approximateCount(options.maxPredictedTets)
      << " (set allowLargeOutput to proceed)";
    if (!shortfall.empty())
    {
      o << "; they " << shortfall << ", so coarsen the metric instead";
    }
  }
  else
  {
    o << "which " << shortfall << ": coarsen the metric (larger sizes, or a lower complexity)";
  }
  return o.str();
}
/// From this cycle on the optimisation also stops when its changes plateau (a lattice: always). A
/// 10^4:1 graded layer still converges past it (changes 5.9k, 3.0k, 1.3k, ... down to 0.2% at cycle
/// 15: min Q 1e-6 -> 0.57, band 96.5 -> 99.6% against a stop at 10), while polar-1 churns about 3k
/// changes per cycle for ever (its cycles 11-30 gained 1.4% in band for twice the time).
constexpr int kPlateauFromCycle = 10;
/// An orthogonal lattice grown from an input with fewer edges in band than this is grown a
/// second time, into the first result emptied of its interior points. The first lattice grows
/// against a surface only split to size (the input's own triangulation refined); the second
/// against the surface the first optimisation smoothed and flipped. Cube-linear h0=0.001 from
/// the 10^3 box (45% in band): orthogonality median 19.8 -> 13.8 deg, band 94.5 -> 95.6%,
/// 0.6 -> 1.1 s; from a 20^3 box 29.1 -> 19.2 deg, 87.6 -> 93.6%. From an input already
/// adapted (polar-1's second pass, 85% in band) it doubled the time for no gain.
constexpr double kRefillBelowInputBand = 0.75;
/// The same for a straight lattice with wall traces: its second fill also finds the traces
/// the first put on the surface (LatticeWallTraces.h). Up to Auto's own threshold for keeping
/// an orthogonal input (85%), as the CLI protocol's cube-linear second pass (82% in band)
/// gained from it: orthogonality median 9.8 -> 2.0 deg, band 90.8 -> 91.2%, 1.0 -> 1.6 s.
/// Polar-1's third pass (the flood, 85% in band) gained only 0.05 of min Q for twice the time.
constexpr double kRefillStraightBelowInputBand = 0.85;
/// A lattice's own edge-length target: it trades the band for right angles by design.
constexpr EdgeLengthLimits kLatticeLengths{ 0.4, 2.5 };
/// The range the last-resort operators hold a lattice's edges to: kLatticeLengths with a 2%
/// margin, since new points carry the interpolated metric and an adaptation loop measures them
/// in the metric re-evaluated there. Held to [0.4, 2.5] itself, polar-1 orthogonal's edges
/// sat at 0.4000 in their own metric and 0.3993 re-evaluated (fourth CLI pass).
constexpr EdgeLengthLimits kLatticeOperatorLengths{ 0.41, 2.45 };
/// Worst tet a last-resort collapse of a lattice edge shorter than kLatticeLengths may leave.
constexpr double kLastResortFloorQuality = 0.1;
/// Tets below this quality after the last stage get the worst-tet repair. Over the Core
/// benchmark (h0=0.001, 2 passes), 8^3-16^3 box inputs and the geometry sweep (20 runs) the
/// worst tet rose in 15 (cube-linear orthogonal 0.355 -> 0.401, annulus orthogonal 0.310 ->
/// 0.389, polar-1 orthogonal 0.146 -> 0.263, twist Hessian orthogonal 0.163 -> 0.200), was
/// unchanged in 4 and fell in one second pass (from a different first-pass output); 0.3
/// raised fewer.
constexpr double kRepairBelowQuality = 0.4;
/// Tets below this quality after the last stage are first mended by swaps and collapses
/// (WorstTetRepair.h mendPoorTets), any edge length allowed on a standard mesh (a solver
/// fails on its worst tet, not on an edge of 0.6), the lattice's operator range on a lattice.
/// Polar-1 h0=0.001 standard, 2 passes from the 10^3 box: pass 1 min Q 0.001 -> 0.292 (0.169
/// mending below 0.1), band 93.9 -> 94.0%, mean Q 0.683 -> 0.687; the second pass then keeps
/// its input (Auto: min Q >= 0.05): 96.8% in band, min Q 0.300, in half the time. Its kept
/// pass from the same first-pass output: min Q 0.008 -> 0.261, band 96.55 -> 96.42%.
/// Cube-linear unchanged (no tet below). It replaces a pattern search alone within [0.5, 2]
/// below 0.3 (fifth CLI pass of polar-1 standard: min Q 0.153 -> 0.252 then), which found
/// nothing more after it.
constexpr double kMendBelowQuality = 0.3;
/// A metric size above this multiple of the domain's bounding-box diagonal cannot be met by
/// any tet of the domain; the summary says so (a robustness sweep's hx = hy = 20 in a unit box
/// gave Q 3e-8 with no word of why).
constexpr double kMetricLargerThanDomainRatio = 4.0;

std::string where(const Vec3& p)
{
  std::ostringstream o;
  o.precision(6);
  o << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return o.str();
}

/// Why the targets may be out of reach with keepInputBoundary: the share of the frozen
/// surface's edges outside [1/sqrt2, sqrt2] in the metric when above 10% ("" otherwise). The
/// tets against a surface that does not conform cannot conform either (a boundary-layer
/// grid's surface under its own solution's metric: 23% of the volume's edges out of band and
/// minimum quality 1.5e-6, all at the wall).
std::string frozenSurfaceMisfit(AdaptContext& ctx)
{
  const MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::array<int, 2>> edges;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (!mesh.alive(static_cast<int>(t)))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.neighbours[t][i] >= 0)
      {
        continue;
      }
      const std::array<int, 3> f = mesh.faceKey(static_cast<int>(t), i);
      for (int k = 0; k < 3; ++k)
      {
        edges.push_back({ { std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]) } });
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t out = 0;
  double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    out += (l < 1.0 / std::sqrt(2.0) || l > std::sqrt(2.0)) ? 1 : 0;
    shortest = std::min(shortest, l);
    longest = std::max(longest, l);
  }
  const double share = edges.empty() ? 0.0 : static_cast<double>(out) / edges.size();
  if (!(share > 0.1))
  {
    return {};
  }
  std::ostringstream o;
  o.precision(3);
  o << "the frozen input boundary (keep input boundary) has " << 100.0 * share
    << "% of its edges outside [1/sqrt2, sqrt2] in the metric (" << shortest << " to " << longest
    << "): the tets against it cannot conform; let the boundary adapt, or give it the metric's "
       "sizes";
  return o.str();
}

void summarise(AdaptContext& ctx)
{
  MutableTetMesh& mesh = ctx.mesh;
  AdaptStats& st = ctx.stats;
  std::vector<std::array<int, 2>> edges;
  mesh.edges(edges);
  std::size_t inBand = 0;
  double lmin = 1e300, lmax = 0.0;
  Vec3 worstLong = Vec3::Zero(), worstShort = Vec3::Zero();
  bool shortestBetweenCorners = false;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    if (l >= 1.0 / std::sqrt(2.0) && l <= std::sqrt(2.0))
    {
      ++inBand;
    }
    if (l < lmin)
    {
      lmin = l;
      worstShort = 0.5 * (mesh.points[e[0]] + mesh.points[e[1]]);
      shortestBetweenCorners =
        mesh.kind[e[0]] == VertexKind::Corner && mesh.kind[e[1]] == VertexKind::Corner;
    }
    if (l > lmax)
    {
      lmax = l;
      worstLong = 0.5 * (mesh.points[e[0]] + mesh.points[e[1]]);
    }
  }
  double qmin = 1e300, qsum = 0.0;
  std::size_t nt = 0;
  Vec3 worstQ = Vec3::Zero();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (!mesh.alive(static_cast<int>(t)))
    {
      continue;
    }
    const double q = ctx.ugawgQuality(mesh.tets[t]); // as the quality report measures it
    qsum += q;
    ++nt;
    if (q < qmin)
    {
      qmin = q;
      worstQ = mesh.centroid(t);
    }
  }
  st.edgesInBand =
    edges.empty() ? 0.0 : static_cast<double>(inBand) / static_cast<double>(edges.size());
  st.minEdgeLength = edges.empty() ? 0.0 : lmin;
  st.maxEdgeLength = lmax;
  st.minQuality = nt ? qmin : 0.0;
  st.meanQuality = nt ? qsum / static_cast<double>(nt) : 0.0;
  st.targetsNotMet.clear();
  if (!st.metricLargerThanDomain.empty())
  {
    st.targetsNotMet.push_back(st.metricLargerThanDomain);
  }
  if (!st.surfaceBudgetMessage.empty())
  {
    st.targetsNotMet.push_back(st.surfaceBudgetMessage);
  }
  if (!st.placementFallback.empty())
  {
    st.targetsNotMet.push_back(st.placementFallback);
  }
  // An edge between two kept corners (every turn of an input ridge is one) is the input's own
  // spacing: no operator may move or remove either end.
  const std::string shortestWhy = shortestBetweenCorners ? " (between two kept input corners)" : "";
  std::ostringstream o;
  o.precision(4);
  if (!st.vertexCapStage.empty())
  {
    o << "vertex cap: " << ctx.maxVertices << " live vertices (";
    if (st.vertexCapByMemory)
    {
      o << "what " << ctx.options.memoryBudgetBytes / 1e9 << " GB of memory holds";
    }
    else
    {
      o << ctx.options.vertexCapFactor << "x the " << approximateCount(st.predictedVertices)
        << " predicted in the volume and on the surface";
    }
    o << ") were reached in the " << st.vertexCapStage
      << " stage, which refused further points there: the metric asks for more points than "
         "the operators could place and keep";
    st.targetsNotMet.push_back(o.str());
  }
  // A lattice is held to the orthogonal placement's own targets (every edge in [0.4, 2.5],
  // quality >= 0.2): it trades the band for right angles by design.
  const bool lattice = meshIsLattice(st, ctx.options);
  const double minQualityTarget = lattice ? 0.2 : 0.45;
  if (!lattice && st.edgesInBand < 0.995)
  {
    o.str("");
    o << "edges in [1/sqrt2, sqrt2]: " << 100.0 * st.edgesInBand << "% < 99.5%; shortest " << lmin
      << " at " << where(worstShort) << shortestWhy << ", longest " << lmax << " at "
      << where(worstLong);
    st.targetsNotMet.push_back(o.str());
  }
  if (lattice && !(kLatticeLengths.allows(lmin) && kLatticeLengths.allows(lmax)))
  {
    o.str("");
    o << "edges outside [" << kLatticeLengths.shortest << ", " << kLatticeLengths.longest
      << "]: shortest " << lmin << " at " << where(worstShort) << shortestWhy << ", longest "
      << lmax << " at " << where(worstLong);
    st.targetsNotMet.push_back(o.str());
  }
  if (st.minQuality < minQualityTarget)
  {
    o.str("");
    o << "minimum quality " << st.minQuality << " < " << minQualityTarget << " at "
      << where(worstQ);
    st.targetsNotMet.push_back(o.str());
  }
  if (ctx.options.keepInputBoundary && !st.targetsNotMet.empty())
  {
    const std::string why = frozenSurfaceMisfit(ctx);
    if (!why.empty())
    {
      st.targetsNotMet.push_back(why);
    }
  }
}

void extract(MutableTetMesh& mesh, AdaptResult& r)
{
  std::vector<int> remap(mesh.points.size(), -1);
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (mesh.vertexTet[v] >= 0)
    {
      remap[v] = static_cast<int>(r.points.size());
      r.points.push_back(mesh.points[v]);
      r.pointMetrics.push_back(mesh.metrics[v]);
      r.pointKind.push_back(static_cast<int>(mesh.kind[v]));
    }
  }
  std::vector<int> newIndex(mesh.tets.size(), -1);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (!mesh.alive(static_cast<int>(t)))
    {
      continue;
    }
    newIndex[t] = static_cast<int>(r.tets.size());
    const auto& v = mesh.tets[t];
    r.tets.push_back({ { remap[v[0]], remap[v[1]], remap[v[2]], remap[v[3]] } });
    r.tetRegion.push_back(mesh.region[t]);
  }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (!mesh.alive(static_cast<int>(t)))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int n = mesh.neighbours[t][i];
      if (mesh.faceTag[t][i] < 0 || (n >= 0 && n < static_cast<int>(t)))
      {
        continue;
      }
      // Outward for a positive tet: TetMesh's kTetFaceVertices convention.
      static constexpr int fv[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
      const auto& v = mesh.tets[t];
      r.boundaryFaces.push_back({ { remap[v[fv[i][0]]], remap[v[fv[i][1]]], remap[v[fv[i][2]]] } });
      r.boundaryFaceTags.push_back(mesh.faceTag[t][i]);
    }
  }
}
/// Volume of the input's cells and the volume their boundary faces enclose (divergence
/// theorem over the faces of one tet, outward). They agree for a mesh whose cells tile the
/// domain; cells that overlap (a tangled mesh whose folded cells were re-oriented) cover part
/// of it twice and make the first larger.
std::array<double, 2> cellAndEnclosedVolume(const MutableTetMesh& mesh)
{
  double cells = 0.0, enclosed = 0.0;
  // Fluxes about a point of the domain, not the coordinate origin: far-away coordinates would
  // cancel digits away.
  const Vec3 origin = mesh.points.empty() ? Vec3::Zero() : mesh.points.front();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const auto& v = mesh.tets[t];
    const Vec3& o = mesh.points[v[0]];
    cells += tetVolume(o, mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.neighbours[t][i] < 0)
      {
        const auto f = tetFace(v, i);
        const Vec3& a = mesh.points[f[0]];
        enclosed += (mesh.points[f[1]] - a).cross(mesh.points[f[2]] - a).dot(a - origin) / 6.0;
      }
    }
  }
  return { { cells, enclosed } };
}

/// Measures the input's conformity into the stats and applies options.inputPoints.
bool decideInputPoints(AdaptContext& ctx)
{
  const AdaptOptions& options = ctx.options;
  AdaptStats& stats = ctx.stats;
  const bool orthogonal = options.placement == PointPlacement::Orthogonal;
  const InputConformity c = measureInputConformity(ctx, orthogonal);
  stats.inputEdgesInBand = c.edgesInBand;
  stats.inputMinQuality = c.minUgawgQuality;
  stats.inputAligned = c.aligned;
  stats.inputConformed = conformsEnough(c, orthogonal);
  stats.inputPointsKept = options.inputPoints == InputPoints::Keep ||
    (options.inputPoints == InputPoints::Auto && stats.inputConformed);
  if (stats.inputPointsKept)
  {
    stats.placementUsed = "input";
  }
  return stats.inputPointsKept;
}
} // namespace

std::string metricLargerThanDomain(
  const std::vector<Vec3>& points, const std::vector<Metric>& metrics)
{
  if (points.empty())
  {
    return {};
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  const double largest = measureRange(metrics.data(), metrics.size()).hMax;
  if (!(largest > kMetricLargerThanDomainRatio * diagonal))
  {
    return {};
  }
  std::ostringstream o;
  o.precision(4);
  o << "metric: its largest size " << largest << " is " << largest / diagonal
    << "x the domain's bounding-box diagonal " << diagonal
    << ": no tet can be unit along that direction, expect flat, poor tets (clamp the sizes to "
       "the domain, e.g. Metric From Field's maximum size)";
  return o.str();
}

double predictTetCount(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets,
  const std::vector<Metric>& vertexMetrics)
{
  double c = 0.0;
  for (const auto& t : tets)
  {
    double s = 0.0;
    for (int v : t)
    {
      s += std::sqrt(std::max(0.0, vertexMetrics[v].determinant()));
    }
    c += std::abs(tetVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]])) * 0.25 * s;
  }
  return c * 6.0 * std::sqrt(2.0);
}

namespace
{
/// Changes fell by less than 15% over the last two cycles: the cycles churn in place.
bool changesPlateaued(const std::vector<std::size_t>& changes)
{
  const std::size_t n = changes.size();
  return n >= 3 &&
    static_cast<double>(changes[n - 1]) >= 0.85 * static_cast<double>(changes[n - 3]);
}

/// Share of the optimisation done before cycle `it`: the larger of the cycles used against the
/// cap, and how far the changes have fallen from the first cycle's towards the convergence
/// threshold (logarithmically: they fall geometrically). Against the cap alone the bar stopped
/// at 44% of the stage when a 10M-tet run converged after 9 of 30 cycles, 230 s without a word.
double optimisationShareDone(
  const std::vector<std::size_t>& changes, std::size_t converged, int it, int cycleCap)
{
  double share = static_cast<double>(it) / std::max(1, cycleCap);
  if (!changes.empty())
  {
    const double first = static_cast<double>(std::max<std::size_t>(1, changes.front()));
    const double now = static_cast<double>(std::max<std::size_t>(1, changes.back()));
    const double target = static_cast<double>(std::max<std::size_t>(1, converged));
    if (first > target)
    {
      share = std::max(share, std::log(first / now) / std::log(first / target));
    }
  }
  return std::clamp(share, 0.0, 1.0);
}

/// The optimisation cycles, until a cycle changes less than 0.2% of the tets or the
/// iteration cap; progress over the current stage's range (the stage timer's).
void optimise(AdaptContext& ctx, bool keptInput)
{
  const double from = ctx.stageFrom, to = ctx.stageTo;
  MutableTetMesh& mesh = ctx.mesh;
  AdaptStats& stats = ctx.stats;
  const AdaptOptions& options = ctx.options;
  const OptimizationBands bands = optimizationBandsFor(stats, options);
  // A lattice keeps the ten cycles it was tuned with: polar-1's flood ran 16 + 15 cycles to its
  // plateau and its fifth CLI pass lost 0.8% in band and half its minimum quality.
  const bool lattice = meshIsLattice(stats, options);
  const int cycleCap =
    lattice ? std::min(options.maxIterations, kPlateauFromCycle) : options.maxIterations;
  const std::size_t firstCycle = stats.changesPerIteration.size(); // a refill's cycles follow
  double done = 0.0;
  for (int it = 0; it < options.maxIterations; ++it)
  {
    const std::vector<std::size_t> stageChanges(
      stats.changesPerIteration.begin() + firstCycle, stats.changesPerIteration.end());
    done =
      std::max(done, optimisationShareDone(stageChanges, mesh.liveTetCount() / 500, it, cycleCap));
    ctx.progress.progress(from + (to - from) * done, "optimisation");
    ++stats.iterations;
    const auto c0 = Clock::now();
    // Within the cycle the bar moves by up to one cycle's share of the cap.
    const double cycleStart = done;
    auto stepDone = [&](double share)
    {
      done = std::min(1.0, std::max(done, cycleStart + share / std::max(1, cycleCap)));
      ctx.progress.progress(from + (to - from) * done, "optimisation");
    };
    std::size_t changes = optimizationCycle(ctx, bands, stepDone);
    if (keptInput || it >= kSliverRemovalFromCycle)
    {
      changes += removeSliverVertices(ctx, kSliverQuality);
    }
    stats.changesPerIteration.push_back(changes);
    stats.secondsPerIteration.push_back(std::chrono::duration<double>(Clock::now() - c0).count());
    // Converged when a cycle changes less than 0.2% of the tets (later cycles only churn).
    // A kept input may stop after its first cycle: it conformed already, and the repeated
    // cycles only re-smoothed it by tiny steps (cube-linear kept pass: 3 cycles, 66, 20 and 6
    // changes, 0.5 s; the same band and quality after one).
    const int minCycles = keptInput ? 0 : 2;
    if (changes == 0 || (it >= minCycles && changes * 500 < mesh.liveTetCount()))
    {
      break;
    }
    if (it + 1 >= kPlateauFromCycle && (lattice || changesPlateaued(stats.changesPerIteration)))
    {
      break;
    }
  }
}

/// The worst-tet repair after the last stage (WorstTetRepair.h): the mending of tets below
/// kMendBelowQuality, a lattice's last-resort operators for edges outside [0.41, 2.45] (after
/// the mending, whose collapses check the longest edge only), the pattern search below
/// kRepairBelowQuality, then the swaps around the moved vertices. The search keeps every edge
/// within the placement's own length target: the band for standard meshes (allowing the
/// lattice's [0.5, 2] there for every tet below 0.4 cost 1-1.6% of the band on polar-1 and
/// the twist coarsening), [0.41, 2.45] for a lattice.
void repairWorstTetsLast(AdaptContext& ctx)
{
  const OptimizationBands bands = optimizationBandsFor(ctx.stats, ctx.options);
  const bool lattice = meshIsLattice(ctx.stats, ctx.options);
  const EdgeLengthLimits limits =
    lattice ? kLatticeOperatorLengths : EdgeLengthLimits{ bands.collapseBelow, bands.splitAbove };
  std::size_t moved =
    mendPoorTets(ctx, kMendBelowQuality, lattice ? kLatticeOperatorLengths : EdgeLengthLimits{});
  if (lattice)
  {
    removeEdgesLongerThan(ctx, kLatticeOperatorLengths, kLastResortFloorQuality);
    removeEdgesShorterThan(ctx, kLatticeOperatorLengths, kLastResortFloorQuality);
  }
  moved += repairWorstTets(ctx, kRepairBelowQuality, limits);
  if (moved > 0)
  {
    // A lattice's swaps keep its hard range: unbounded, they undid the last-resort splits
    // (polar-1 orthogonal pass 1: longest edge 2.49 -> 3.17).
    reconnectionSweep(ctx, bands.swapBelow, 1e-3, lattice ? limits : bands.keepLengths);
  }
}
} // namespace

AdaptResult adaptMesh(
  const AdaptInput& input, const AdaptOptions& options, ProgressObserver& progress)
{
  AdaptResult result;
  const auto t0 = Clock::now();
  if (!input.points || !input.tets || !input.metric)
  {
    result.message = "adaptMesh: points, tets and metric are required";
    return result;
  }
  const auto& pts = *input.points;
  const auto& tets = *input.tets;
  if (tets.empty())
  {
    result.message = "adaptMesh: the input has no tetrahedra";
    return result;
  }
  if (input.pointMetrics && input.pointMetrics->size() != pts.size())
  {
    result.message = "adaptMesh: pointMetrics must have one entry per point";
    return result;
  }
  if (input.tetRegion && input.tetRegion->size() != tets.size())
  {
    result.message = "adaptMesh: tetRegion must have one entry per tet";
    return result;
  }
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    for (int v : tets[t])
    {
      if (v < 0 || v >= static_cast<int>(pts.size()))
      {
        result.message = "adaptMesh: tet " + std::to_string(t) + " has a point id out of range";
        return result;
      }
    }
    const auto& v = tets[t];
    if (!isPositiveTet(pts[v[0]], pts[v[1]], pts[v[2]], pts[v[3]]))
    {
      result.message = "adaptMesh: input tet " + std::to_string(t) +
        " is inverted or flat (tetrahedralise with CellTetrahedralizer, which re-orients)";
      return result;
    }
  }
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AdaptStats& stats = result.stats;
  AdaptContext ctx(mesh, boundary, *input.metric, options, stats, progress);
  StageTimer timer(ctx, progress);
  try
  {
    timer.begin("check", 0.0);
    if (!mesh.build(pts, tets, input.tetRegion))
    {
      result.message =
        "adaptMesh: the input is not a manifold tet mesh (a face is shared by 3+ tets)";
      return result;
    }
    const auto [cellVolume, enclosedVolume] = cellAndEnclosedVolume(mesh);
    // Round-off in both sums stays far below 1e-9 of the volume (1e-13 for 10^6 tets); the
    // 12 folded corner cells of a cube mapped onto a ball overlap by 4e-7 of it.
    if (!(std::abs(cellVolume - enclosedVolume) <= 1e-9 * std::abs(cellVolume)))
    {
      std::ostringstream o;
      o.precision(8);
      o << "adaptMesh: the input cells overlap (a tangled mesh: their volume " << cellVolume
        << " exceeds the " << enclosedVolume
        << " their boundary encloses; folded cells re-oriented are one cause). Untangle the input "
           "first";
      result.message = o.str();
      return result;
    }
    stats.inputVertices = pts.size();
    stats.inputTets = tets.size();
    for (std::size_t v = 0; v < pts.size(); ++v)
    {
      ctx.poll();
      const Metric m = input.pointMetrics ? (*input.pointMetrics)[v] : ctx.metricAt(pts[v]);
      const double d = m.determinant();
      if (!std::isfinite(d) || !(d > 0.0))
      {
        result.message =
          "adaptMesh: the metric at point " + std::to_string(v) + " is not positive definite";
        return result;
      }
      mesh.setMetric(static_cast<int>(v), m);
    }
    stats.metricLargerThanDomain = metricLargerThanDomain(pts, mesh.metrics);
    stats.predictedTets = predictTetCount(pts, tets, mesh.metrics);
    result.message = refusalOfPrediction(stats.predictedTets, options);
    if (!result.message.empty())
    {
      return result;
    }
    const bool keepPoints = decideInputPoints(ctx);

    timer.begin("surface", 0.05);
    boundary.build(mesh, options.featureAngleDeg, input.taggedFaces, input.faceTags);
    // The cap counts the surface's predicted points too: in a domain thin in the metric they
    // are as many as the volume's (a slab 1.3 units thick: 10.7k and 10.1k), and a cap sized
    // from the volume alone stopped the optimisation's transient splits there with a warning
    // that blamed the metric.
    stats.predictedVertices =
      stats.predictedTets / kTetsPerVertex + predictSurfaceVertexCount(mesh);
    // Within the memory budget too, for predictions that fall short of the output.
    const double capByMemory = options.memoryBudgetBytes > 0.0
      ? options.memoryBudgetBytes / kPeakBytesPerTet / kTetsPerVertex
      : static_cast<double>(kMaxVertexCount);
    const double capByPrediction =
      std::max(1000.0, options.vertexCapFactor * stats.predictedVertices);
    const double capLimit = std::min(capByMemory, static_cast<double>(kMaxVertexCount));
    stats.vertexCapByMemory = options.memoryBudgetBytes > 0.0 && capByPrediction > capByMemory;
    ctx.maxVertices = pts.size() + static_cast<std::size_t>(std::min(capByPrediction, capLimit));
    stats.corners = boundary.cornerCount();
    adaptSurface(ctx);

    // The coarse input's interior points are removed (before placement where collapses
    // allow, after it for the rest) so that they neither block nor distort the new points.
    timer.begin("cleanup", 0.15);
    ctx.inputVertexCount = pts.size();
    if (!keepPoints)
    {
      removeCoarseInputPoints(ctx, kCoarseRemovalFloorQuality, 3);
    }

    // Every stage is timed even when kept points skip it: the summary keeps one shape.
    timer.begin("placement", 0.2, 0.4);
    if (!keepPoints)
    {
      placeVolumePoints(ctx);
    }
    timer.begin("cleanup_after_placement", 0.4);
    if (!keepPoints)
    {
      removeCoarseInputPoints(ctx, 1e-4, 1);
    }
    ctx.inputVertexCount = 0;

    timer.begin("optimisation", 0.45, 0.7);
    reorderSpatially(ctx, kSpatialOrderMinTets);
    optimise(ctx, keepPoints);

    // The lattice is grown a second time, into the optimised mesh emptied of its interior
    // points; the optimised surface stays (see kRefillBelowInputBand).
    timer.begin("refill", 0.7, 0.8);
    const bool refill = !keepPoints && options.refillLattice && meshIsLattice(stats, options) &&
      stats.inputEdgesInBand <
        (stats.pointLocalFlood ? kRefillBelowInputBand : kRefillStraightBelowInputBand);
    if (refill)
    {
      stats.latticeRefilled = true;
      ctx.inputVertexCount = mesh.points.size();
      removeCoarseInputPoints(ctx, kCoarseRemovalFloorQuality, 3);
      placeVolumePoints(ctx);
      removeCoarseInputPoints(ctx, 1e-4, 1);
      ctx.inputVertexCount = 0;
      ctx.sweeps = {};
    }
    timer.begin("refill_optimisation", 0.8, 0.93); // up to the repair stage's start
    if (refill)
    {
      reorderSpatially(ctx, kSpatialOrderMinTets);
      optimise(ctx, false);
    }
    timer.begin("repair", 0.93);
    if (options.maxIterations > 0)
    {
      repairWorstTetsLast(ctx); // part of the optimisation: none when no cycle is asked for
    }

    timer.begin("output", 0.95);
    summarise(ctx);
    stats.ridgeEdges = boundary.ridgeEdgeCount();
    extract(mesh, result);
    stats.vertices = result.points.size();
    stats.tets = result.tets.size();
    timer.end();
  }
  catch (const AbortedError&)
  {
    AdaptResult aborted;
    aborted.ok = false;
    aborted.message = "aborted";
    return aborted;
  }
  stats.totalSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
  progress.progress(1.0, "output");
  result.ok = true;
  result.message = "ok";
  return result;
}

} // namespace metricalign
