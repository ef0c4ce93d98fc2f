/// \file EdgeSplit.h
/// \brief Split of an edge at its metric midpoint, boundary points projected onto the input.
///
/// With l_a, l_b the end lengths of the edge, a metric varying geometrically along it gives
/// the arc-length midpoint at t = ln((1 + r) / 2) / ln r, r = l_b / l_a (t = 1/2 when r ~ 1).
/// Each tet of the edge's shell becomes two; a ridge split point is projected onto the input
/// ridge polyline, a surface one onto its input patch. Refused (mesh untouched) if any new tet
/// is not certainly positive or has quality below `minQuality`.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Parameter of the metric midpoint along an edge with end lengths la, lb.
double metricMidpointParameter(double la, double lb);

/// Splits edge (a, b); returns the new vertex id or -1.
/// `minDistance` > 0 also refuses a point closer than that (metric) to a vertex of the shell
/// (two long edges of one tet split at nearby points would leave a very short edge).
int splitEdge(AdaptContext& ctx, int a, int b, double minQuality, double minDistance = 0.0);

} // namespace metricalign
