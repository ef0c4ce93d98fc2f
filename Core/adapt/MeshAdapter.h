/// \file MeshAdapter.h
/// \brief Entry point of the metric-aligned tetrahedral mesh generator (AFLR-style).
///
/// Pipeline (each stage reported to the progress observer by name):
///  "check"        input validation; predicted output size 8.49 x integral of sqrt(det M)
///                 (on the input tets), refused above options.maxPredictedTets unless
///                 options.allowLargeOutput;
///  "surface"      boundary model (patches, ridges, corners) and surface adaptation;
///  "placement"    volume points by the chosen strategy, metric Delaunay cavity insertion;
///  "cleanup"      removal of the coarse input's interior points before placement;
///  "cleanup_after_placement"  the same for those the placement unblocked;
///  "optimisation" cycles of split / collapse / reconnection / smoothing (maxIterations);
///  "refill"       orthogonal placement from an input far from the metric (< 85% of its edges
///                 in band for a straight lattice, < 75% for the point-local flood;
///                 options.refillLattice): the optimised mesh loses its interior
///                 points and the lattice grows again against the optimised surface;
///  "refill_optimisation"  the optimisation cycles again (maxIterations more at most);
///  "repair"       lattice edges still under 0.4 are lengthened or collapsed (last resort,
///                 tets kept above 0.1), then the vertices of tets still below quality 0.4
///                 move to raise their balls' worst tet (WorstTetRepair.h; not with
///                 maxIterations 0);
///  "output"       compaction, own summary and the list of targets not met.
/// The mesh is valid at every step (every new tet certainly positive). Deterministic.
#pragma once

#include "adapt/AdaptOptions.h"
#include "adapt/AdaptStats.h"
#include "common/Progress.h"
#include "metric/MetricField.h"

#include <array>
#include <string>
#include <vector>

namespace metricalign
{

struct AdaptInput
{
  /// Tetrahedralised input: positively oriented, conforming.
  const std::vector<Vec3>* points = nullptr;
  const std::vector<std::array<int, 4>>* tets = nullptr;
  /// Region id per tet, or null (one region).
  const std::vector<int>* tetRegion = nullptr;
  /// Boundary-region ids of input boundary faces (by vertex ids), optional.
  const std::vector<std::array<int, 3>>* taggedFaces = nullptr;
  const std::vector<int>* faceTags = nullptr;
  const MetricField* metric = nullptr;
  /// The metric at each input point, optional (when the metric is known there, e.g. the
  /// background mesh's own point data): then the metric is not evaluated at the input points.
  const std::vector<Metric>* pointMetrics = nullptr;
};

struct AdaptResult
{
  bool ok = false;
  std::string message;
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<Metric> pointMetrics;
  std::vector<int> tetRegion;
  /// Boundary and interface faces, outward for the domain boundary; and their tags.
  std::vector<std::array<int, 3>> boundaryFaces;
  std::vector<int> boundaryFaceTags;
  /// Per output point: 0 interior, 1 surface, 2 ridge, 3 corner.
  std::vector<int> pointKind;
  AdaptStats stats;
};

/// Empty, or a message when the metric's largest size exceeds the points' bounding-box diagonal
/// 4 times over (no tet of the domain can be unit along it).
std::string metricLargerThanDomain(
  const std::vector<Vec3>& points, const std::vector<Metric>& metrics);

/// Predicted output tet count 8.49 x sum_tets |V| mean(sqrt det M at the vertices).
double predictTetCount(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets,
  const std::vector<Metric>& vertexMetrics);

AdaptResult adaptMesh(
  const AdaptInput& input, const AdaptOptions& options, ProgressObserver& progress);

} // namespace metricalign
