/// \file LatticePlacement.h
/// \brief Metric-orthogonal (right-angle advancing point) volume placement.
///
/// The front is a queue of points, started from one seed per connected component; each point
/// proposes its six steps along the local principal directions (PointPlacement.h) and every
/// accepted point joins the queue, so points grow as a lattice in metric space. Alternate
/// lattice points are weighted in the cavity test so lattice cells split into right-corner
/// tets. Candidates outside the domain or too close to a point are refused. FIFO order:
/// deterministic.
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/MeshOptimization.h"

namespace metricalign
{

/// Returns the number of points inserted.
std::size_t placeLattice(AdaptContext& ctx);

/// Optimisation bands that keep the lattice (repair only what leaves [0.4, 2.5] or is poor).
OptimizationBands latticeOptimizationBands();

} // namespace metricalign
