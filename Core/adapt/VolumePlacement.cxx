#include "adapt/VolumePlacement.h"

#include "adapt/FrontPlacement.h"
#include "adapt/LatticePlacement.h"

namespace metricalign
{

std::size_t placeVolumePoints(AdaptContext& ctx)
{
  std::size_t n = 0;
  switch (ctx.options.placement)
  {
    case PointPlacement::Standard:
      n = placeFromFrontFaces(ctx, false);
      break;
    case PointPlacement::Aligned:
      n = placeFromFrontFaces(ctx, true);
      break;
    case PointPlacement::Orthogonal:
      n = placeLattice(ctx);
      break;
  }
  ctx.stats.inserted += n;
  return n;
}

OptimizationBands optimizationBandsFor(const AdaptOptions& options)
{
  return options.placement == PointPlacement::Orthogonal ? latticeOptimizationBands() : OptimizationBands{};
}

} // namespace metricalign
