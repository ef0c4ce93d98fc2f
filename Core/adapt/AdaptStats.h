/// \file AdaptStats.h
/// \brief What the adapter did: time per stage, operation counts, targets not met.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace metricalign
{

struct AdaptStats
{
  /// (stage name, wall seconds), in execution order.
  std::vector<std::pair<std::string, double>> stageSeconds;
  double totalSeconds = 0.0;
  std::size_t inputVertices = 0;
  std::size_t inputTets = 0;
  std::size_t vertices = 0;
  std::size_t tets = 0;
  std::size_t inserted = 0; ///< volume points inserted by placement
  /// The placement that filled the volume: the requested one, or "standard" after an
  /// orthogonal lattice that could not grow (see VolumePlacement.h).
  std::string placementUsed;
  /// The orthogonal placement grew the point-local flood (a principal frame that turns over
  /// the seed's sheet, LatticePlacement.h), not the straight lattice.
  bool pointLocalFlood = false;
  /// The orthogonal lattice was grown a second time (MeshAdapter.h, "refill").
  bool latticeRefilled = false;
  /// Surface points moved onto the wall traces of the straight lattice (LatticeWallTraces.h),
  /// summed over the fills.
  std::size_t wallTraces = 0;
  /// The input's interior points were kept and adapted in place (no placement ran); then
  /// placementUsed is "input". Input conformity as measured before adapting (InputConformity.h;
  /// inputAligned -1 when not measured).
  bool inputPointsKept = false;
  /// The input met Auto's conformity thresholds (InputConformity.h), whether or not it was kept.
  bool inputConformed = false;
  double inputEdgesInBand = 0.0;
  double inputMinQuality = 0.0;
  double inputAligned = -1.0;
  std::size_t rejectedTooClose = 0; ///< placement candidates refused: too close
  std::size_t rejectedOutside = 0;  ///< placement candidates refused: outside / not insertable
  std::size_t split = 0;
  std::size_t collapsed = 0;
  std::size_t swapped = 0;
  std::size_t smoothed = 0;
  std::size_t ridgeEdges = 0;
  std::size_t corners = 0;
  int iterations = 0;
  /// Topological changes (splits + collapses + swaps) in each optimisation cycle.
  std::vector<std::size_t> changesPerIteration;
  /// Wall seconds of each optimisation cycle.
  std::vector<double> secondsPerIteration;
  /// Wall seconds of the optimisation operators, summed over cycles.
  double splitSeconds = 0.0;
  double collapseSeconds = 0.0;
  double swapSeconds = 0.0;
  double smoothSeconds = 0.0;
  double predictedTets = 0.0;
  /// Base of the vertex cap: the predicted volume points (predictedTets / 5) plus the adapted
  /// surface's predicted points.
  double predictedVertices = 0.0;
  /// True when the memory budget (AdaptOptions::memoryBudgetBytes), not the prediction, set
  /// the vertex cap.
  bool vertexCapByMemory = false;
  double edgesInBand = 0.0; ///< fraction of edges in [1/sqrt2, sqrt2] (adapter's own count)
  double minQuality = 0.0;
  double meanQuality = 0.0;
  double minEdgeLength = 0.0;
  double maxEdgeLength = 0.0;
  /// Which target was not met and where (coordinates of the worst element).
  std::vector<std::string> targetsNotMet;
  /// Set when the surface splits stopped at their point budget (SurfaceAdaptation.h): the
  /// metric across the surface is finer than the input's triangulation can follow.
  std::string surfaceBudgetMessage;
  /// The stage in which an operator first stopped at the live-vertex cap
  /// (AdaptOptions::vertexCapFactor); empty if none did.
  std::string vertexCapStage;
  /// Set when the orthogonal lattice did not connect and the standard front placed instead.
  std::string placementFallback;
  /// Set when a metric size exceeds the domain many times over (MeshAdapter.h).
  std::string metricLargerThanDomain;

  double secondsOf(const std::string& stage) const;
  std::string toJson() const;
};

} // namespace metricalign
