/// \file MeshQuality.h
/// \brief Metric conformity of a tet mesh: per-cell and per-edge measures, summary, histograms.
///
/// Definitions (vertex metrics M_i given at the points):
/// - edge length (UGAWG): l_a = sqrt(v^T M_a v), l_b = sqrt(v^T M_b v),
///   l = (l_a - l_b) / ln(l_a / l_b), or (l_a + l_b) / 2 when nearly equal (Metric.h);
/// - edge alignment: angle to the nearest eigenspace of M_e = exp((log M_a + log M_b) / 2) in
///   metric space (EdgeAlignment.h); aligned when below alignedAngleDeg;
/// - mean ratio: TetQuality.h with the cell's vertex metric of largest determinant (first in
///   local order on ties); 0 for inverted tets (V <= 0), which are counted in invertedTets;
/// - orthogonality deviation: TetQuality.h in the cell-mean metric exp(mean of the 4 log M_i);
/// - metric volume of a cell: V * mean of sqrt(det M_i) over its 4 vertices (signed);
///   complexity = sum of |metric volume|.
/// Statistics and fractions: QualitySummary.h. Histograms (counts sum to the finite values; out
/// of range values go to the end bins), in this order: "metric edge length" on [0, 2 sqrt2]
/// (so with a multiple of 4 bins, 1/sqrt2 and sqrt2 are bin edges), "mean ratio quality" on
/// [0, 1], "alignment angle" (deg) on [0, acos(1/sqrt3)], "orthogonality deviation" (deg) on
/// [0, 90].
#pragma once

#include "common/Progress.h"
#include "mesh/MeshEdges.h"
#include "metric/Metric.h"
#include "quality/Histogram.h"
#include "quality/QualitySummary.h"

#include <array>
#include <vector>

namespace metricalign
{

struct MeshQualityOptions
{
  /// Edges whose alignment angle is below this are "aligned" (degrees, (0, 90]).
  double alignedAngleDeg = 10.0;
  /// Eigenvalues whose ratio is <= this are one eigenspace for the alignment angle (>= 1).
  double eigenvalueTieRatio = 1.01;
  /// Bins per histogram (>= 1).
  int histogramBins = 40;
  /// Worker threads; 0 = std::thread::hardware_concurrency(). Results are identical for any count.
  int threads = 0;
};

/// Per-tet arrays, indexed like the input tets.
struct CellQuality
{
  std::vector<double> meanRatio;
  std::vector<double> edgeLengthMin;
  std::vector<double> edgeLengthMax;
  std::vector<double> metricVolume;
  std::vector<double> alignmentMeanDeg;
  std::vector<double> alignmentMaxDeg;
  std::vector<double> orthogonalityDeviationDeg;
  std::vector<int> alignedEdgeCount;
};

/// Per unique edge arrays, indexed like MeshEdges::edges.
struct EdgeMeasures
{
  std::vector<double> length;
  std::vector<double> alignmentDeg;
};

/// Wall-clock seconds per stage (informative; not part of the deterministic output).
struct QualityTimings
{
  double points = 0.0;
  double edgeExtraction = 0.0;
  double edges = 0.0;
  double cells = 0.0;
  double summary = 0.0;
};

struct MeshQualityResult
{
  CellQuality cells;
  /// Unique edges and the tet -> edge ids (edge arrays below follow this numbering).
  MeshEdges topology;
  EdgeMeasures edges;
  QualitySummary summary;
  std::vector<Histogram> histograms;
  QualityTimings timings;
};

/// Computes all measures. Throws std::invalid_argument when sizes mismatch or a tet references
/// a missing point, AbortedError when the observer asks to stop. Metrics are assumed SPD
/// (non-positive eigenvalues are clamped to 1e-300 before the logarithm).
MeshQualityResult computeMeshQuality(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 4>>& tets, const std::vector<Metric>& pointMetrics,
  const MeshQualityOptions& options, ProgressObserver& progress);

} // namespace metricalign
