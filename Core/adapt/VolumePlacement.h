/// \file VolumePlacement.h
/// \brief Volume point placement: dispatches to the strategy of AdaptOptions::placement
/// (FrontPlacement.h for standard and aligned, LatticePlacement.h for orthogonal).
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/MeshOptimization.h"

namespace metricalign
{

/// Runs the placement of ctx.options.placement; returns the number of points inserted and
/// records the placement used in ctx.stats.placementUsed. An orthogonal lattice that cannot
/// grow (fewer than one point per 20 predicted tets) is completed by the standard front.
std::size_t placeVolumePoints(AdaptContext& ctx);

/// True when the volume is an orthogonal lattice: placed by it, or a kept input that Auto's
/// rule judged aligned under orthogonal placement.
bool meshIsLattice(const AdaptStats& stats, const AdaptOptions& options);

/// The optimisation bands that suit the placement used (the lattice keeps wider bands; so
/// does a kept input that Auto's rule judged aligned, under orthogonal placement; the
/// point-local flood has bands halfway to the standard ones). For a kept
/// input, smoothing also keeps edges within the collapse / split bands.
OptimizationBands optimizationBandsFor(const AdaptStats& stats, const AdaptOptions& options);

} // namespace metricalign
