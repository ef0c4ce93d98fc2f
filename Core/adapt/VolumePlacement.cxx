#include "adapt/VolumePlacement.h"

#include "adapt/FrontPlacement.h"
#include "adapt/InputConformity.h"
#include "adapt/LatticePlacement.h"
#include "common/ApproximateCount.h"

#include <cmath>
#include <sstream>

namespace metricalign
{

namespace
{
/// A lattice that placed fewer than one point per 20 predicted tets (a regular fill places
/// one per 5-6) did not grow: typically every seed sat against the boundary of a mesh whose
/// points are all on its surface (Delaunay3D of a surface). The front fills the rest.
bool latticeCouldNotGrow(const AdaptContext& ctx, std::size_t inserted)
{
  return static_cast<double>(inserted) * 20.0 < ctx.stats.predictedTets;
}

/// Fraction of the edges (between non-transient vertices) longer than 10 in the metric. After
/// a lattice that connected, at most 0.85% are (polar-1, twisted and solution-derived metrics,
/// an anisotropic slab, a 10^3 jump); a 10^4:1 layer graded over 60 lattice steps left 21%,
/// which the optimisation split into 770k tets for 80k predicted (280 s), and a slab 1.3 units
/// thick 18.6% (its fallback: 98.7% in band, min Q 0.50, in 65 s rather than 91 s). (Both
/// measured before the coarse points' removal kept a quality floor, MeshOptimization.h; since,
/// the graded layer connects; the slab still falls back, with 15% between its nodes.)
double farConnectionShare(AdaptContext& ctx)
{
  return farEdgeShare(ctx, [&](int v) { return !ctx.transient(v); });
}
constexpr double kMaxFarConnectionShare = 0.05;
/// The known causes of a lattice that did not grow or connect, for the fallback message: the
/// outcome alone does not tell them apart (a slab 1.3 units thick and a 40:1 metric jump leave
/// alike far edges in a region of constant metric, the part the lattice did not fill).
constexpr const char* kLatticeFailureCauses =
  "a lattice does not cross a metric that changes too fast over one of its steps, nor fill a "
  "part of the domain thinner than about two lattice steps";

} // namespace

std::size_t placeVolumePoints(AdaptContext& ctx)
{
  std::size_t n = 0;
  switch (ctx.options.placement)
  {
    case PointPlacement::Standard:
      n = placeFromFrontFaces(ctx, false);
      ctx.stats.placementUsed = "standard";
      break;
    case PointPlacement::Aligned:
      n = placeFromFrontFaces(ctx, true);
      ctx.stats.placementUsed = "aligned";
      break;
    case PointPlacement::Orthogonal:
    {
      // The lattice may have to be undone (below): the mesh it starts from is kept.
      const MutableTetMesh meshBefore = ctx.mesh;
      const BoundaryModel boundaryBefore = ctx.boundary;
      const std::vector<double> weightBefore = ctx.weight;
      const std::size_t wallTracesBefore = ctx.stats.wallTraces;
      const LatticeFill fill = placeLattice(ctx);
      n = fill.inserted;
      ctx.stats.placementUsed = "orthogonal";
      if (fill.stoppedAtFarShare == 0.0 && latticeCouldNotGrow(ctx, n))
      {
        std::ostringstream o;
        o << "orthogonal placement: the lattice grew only " << n << " points for about "
          << approximateCount(ctx.stats.predictedTets) << " predicted tets ("
          << kLatticeFailureCauses << "); the standard front placed the volume instead";
        ctx.stats.placementFallback = o.str();
        n += placeFromFrontFaces(ctx, false);
        ctx.stats.placementUsed = "standard";
        break;
      }
      const bool stopped = fill.stoppedAtFarShare > 0.0;
      const double far = stopped ? fill.stoppedAtFarShare : farConnectionShare(ctx);
      if (stopped || far > kMaxFarConnectionShare)
      {
        // Undone rather than cleared: its points do not all collapse away, and what is left
        // of them (with the wall traces it moved the surface to) cost the front 20% of the
        // band and all of the minimum quality.
        ctx.mesh = meshBefore;
        ctx.boundary = boundaryBefore;
        ctx.weight = weightBefore;
        ctx.stats.wallTraces = wallTracesBefore; // the surface points they moved are back
        n = placeFromFrontFaces(ctx, false);
        ctx.stats.placementUsed = "standard";
        std::ostringstream o;
        o.precision(3);
        o << "orthogonal placement: the lattice left " << 100.0 * far << "% of "
          << (stopped ? "the edges between its nodes" : "its edges") << " longer than 10 ("
          << kLatticeFailureCauses << "); the standard front placed the volume instead";
        ctx.stats.placementFallback = o.str();
      }
      break;
    }
  }
  ctx.stats.inserted += n;
  return n;
}

bool meshIsLattice(const AdaptStats& stats, const AdaptOptions& options)
{
  // A kept input is treated as a lattice when orthogonal placement was asked for and the
  // input was aligned enough to be kept under Auto's rule (the previous orthogonal pass).
  const bool keptLattice = stats.inputPointsKept &&
    options.placement == PointPlacement::Orthogonal &&
    stats.inputAligned >= ConformityThresholds{}.aligned;
  return stats.placementUsed == "orthogonal" || keptLattice;
}

OptimizationBands optimizationBandsFor(const AdaptStats& stats, const AdaptOptions& options)
{
  OptimizationBands bands;
  if (stats.pointLocalFlood && stats.placementUsed == "orthogonal")
  {
    bands = floodOptimizationBands();
  }
  else if (meshIsLattice(stats, options))
  {
    bands = latticeOptimizationBands();
  }
  if (stats.inputPointsKept && stats.inputConformed)
  {
    // A conforming input is adapted in place: smoothing may not push its edges out of the
    // collapse / split bands (after a re-placement it must, to repair). Polar-1 h0=0.001
    // standard, kept third pass: 92.1% -> 94.9% in band; cube-linear orthogonal: no edge
    // below 0.4 any more. An input kept by force (InputPoints::Keep) that does not conform
    // must be repaired like a re-placed one: held to the bands, the cycles of a coarse
    // two-block grid under a sharp layer made 2.4x the predicted tets with 59% in band in
    // 21 s (65k tets for 68k predicted, 95% in band, 5 s without).
    bands.keepLengths = { bands.collapseBelow, bands.splitAbove };
  }
  return bands;
}

} // namespace metricalign
