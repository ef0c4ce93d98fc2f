/// \file QualitySummary.h
/// \brief Mesh-level figures of metric conformity: counts, edge-length band, quality, alignment.
///
/// Fractions are over all unique edges (edge figures) or all tets (cell figures):
///   edgesInBand = #{edges with 1/sqrt2 <= l <= sqrt2} / edges,
///   alignedEdgeFraction = #{edges with angle < alignedAngleDeg} / edges,
///   qualityBelow01Fraction = #{tets with Q < 0.1} / tets.
/// Complexity C = integral of sqrt(det M), approximated per tet by |V| times the mean of
/// sqrt(det M) at its 4 vertices; regular unit tets give 1 / V_eq ~ 8.49 tets per unit.
/// Statistics (see Statistic.h): edgeLength and alignment over unique edges; meanRatio,
/// orthogonality and metricVolume over tets.
#pragma once

#include "quality/Statistic.h"

#include <cstddef>

namespace metricalign
{

struct QualitySummary
{
  std::size_t vertices = 0;
  std::size_t tets = 0;
  std::size_t edges = 0;
  double edgesInBand = 0.0;
  double alignedEdgeFraction = 0.0;
  /// Threshold used for alignedEdgeFraction, degrees.
  double alignedAngleDeg = 10.0;
  double complexity = 0.0;
  /// tets / complexity (NaN when the complexity is 0).
  double tetsPerComplexity = 0.0;
  Statistic edgeLength{};
  Statistic meanRatio{};
  Statistic alignment{};
  Statistic orthogonality{};
  Statistic metricVolume{};
  double qualityBelow01Fraction = 0.0;
  /// Tets with signed Euclidean volume <= 0 (their mean ratio is 0).
  std::size_t invertedTets = 0;
};

} // namespace metricalign
