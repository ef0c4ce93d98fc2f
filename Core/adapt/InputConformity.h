/// \file InputConformity.h
/// \brief How well the input mesh already fits the metric, and whether to keep its points.
///
/// The adapter normally re-places the volume points (its placement strategies). An input that
/// already conforms - typically the previous pass of an adaptation loop, re-evaluated with a
/// close metric - is better adapted in place by the optimisation cycles alone: re-placing
/// throws away a mesh the optimiser would only have to rebuild, at 2-4x the cost, and an
/// orthogonal lattice would be rebuilt with new seams.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

struct InputConformity
{
  double edgesInBand = 0.0; ///< fraction of edges in [1/sqrt2, sqrt2]
  /// Worst tet by the operators' score (AdaptContext::quality): what the optimiser can mend.
  double minQuality = 0.0;
  double aligned = -1.0; ///< share of edges within 10 deg of a principal axis (-1: not measured)
  double minUgawgQuality = 0.0; ///< worst UGAWG mean ratio, as the quality report measures it
};

/// Conformity thresholds of InputPoints::Auto.
struct ConformityThresholds
{
  double edgesInBand = 0.9;
  /// In place, the optimiser mends tets above ~0.05 but not the near-flat ones a first pass
  /// from a coarse box leaves (polar-1 h0=0.001 through the CLI: inputs at min Q 0.06-0.09
  /// kept gave 96% in band and min Q 0.06-0.12 at 1-2 s per pass, re-placed 92% and 0.05-0.09
  /// at 7-9 s; an input at 0.02 kept its near-flat tets).
  double minQuality = 0.05;
  /// Orthogonal placement only: a mesh below this would keep its chance orientation.
  double aligned = 0.4;
  /// Orthogonal placement's band threshold: its lattice optimisation only repairs what leaves
  /// [0.4, 2.5], so its own output has 90-95% in band (cube-linear 94.6%).
  double latticeEdgesInBand = 0.85;
};

/// Measures the input as built in ctx.mesh (vertex metrics set). The aligned share is measured
/// only when `withAlignment` and the band and quality thresholds pass (it is the costly part).
InputConformity measureInputConformity(AdaptContext& ctx, bool withAlignment,
  const ConformityThresholds& thresholds = ConformityThresholds{});

/// Auto's decision: every measured figure at or above its threshold (needAlignment: the
/// orthogonal placement's band threshold and the aligned share).
bool conformsEnough(const InputConformity& c, bool needAlignment,
  const ConformityThresholds& thresholds = ConformityThresholds{});

} // namespace metricalign
