#include "adapt/VolumePlacement.h"

#include "adapt/FrontPlacement.h"
#include "adapt/InputConformity.h"
#include "adapt/LatticePlacement.h"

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
      n = placeLattice(ctx);
      ctx.stats.placementUsed = "orthogonal";
      if (latticeCouldNotGrow(ctx, n))
      {
        n += placeFromFrontFaces(ctx, false);
        ctx.stats.placementUsed = "standard";
      }
      break;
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
  if (stats.inputPointsKept)
  {
    // A conforming input is adapted in place: smoothing may not push its edges out of the
    // collapse / split bands (after a re-placement it must, to repair). Polar-1 h0=0.001
    // standard, kept third pass: 92.1% -> 94.9% in band; cube-linear orthogonal: no edge
    // below 0.4 any more.
    bands.keepLengths = { bands.collapseBelow, bands.splitAbove };
  }
  return bands;
}

} // namespace metricalign
