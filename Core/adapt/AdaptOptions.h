/// \file AdaptOptions.h
/// \brief Options of the metric-aligned tetrahedral mesh generator (documented defaults).
#pragma once

namespace metricalign
{

/// How new volume points are placed from the front (see PointPlacement.h).
enum class PointPlacement
{
  Standard,  ///< ideal point along the front face's metric normal, at unit-tet height
  Aligned,   ///< same height, along the principal direction nearest that normal
  Orthogonal ///< right-angle advancing point: unit steps along the principal directions
};

/// What happens to the input's interior points (see InputConformity.h).
enum class InputPoints
{
  Auto,    ///< kept when the input already conforms to the metric, else replaced
  Replace, ///< always removed and the volume re-placed by the placement strategy
  Keep     ///< always kept: the mesh is adapted in place by the optimisation cycles only
};

struct AdaptOptions
{
  PointPlacement placement = PointPlacement::Orthogonal;
  /// Auto keeps the input's points when >= 90% of its edges are in [1/sqrt2, sqrt2] and its
  /// worst quality is >= 0.05; for orthogonal placement >= 85% in band and >= 40% aligned.
  InputPoints inputPoints = InputPoints::Auto;
  /// Boundary edges whose faces' normals differ by more than this are ridges [0, 180] deg.
  double featureAngleDeg = 30.0;
  /// Freeze the input boundary surface (no boundary point added, moved or removed).
  bool keepInputBoundary = false;
  /// Optimisation cycles (split / collapse / swap / smooth) after placement [0, 100].
  int maxIterations = 30;
  /// Refuse when the predicted output (8.49 x integral of sqrt det M) exceeds this...
  double maxPredictedTets = 1e8;
  /// ...unless this is set.
  bool allowLargeOutput = false;
  /// Memory the run may use, in bytes (0: no limit). A prediction that cannot fit is refused
  /// even when allowLargeOutput is set, and the vertex cap never exceeds what fits; the filter
  /// passes the host's physical memory.
  double memoryBudgetBytes = 0.0;
  /// Worker threads. The engine is sequential today: values > 1 are accepted and ignored,
  /// so output never depends on it.
  int threads = 1;
  /// Seed for any tie-breaking perturbation (the engine is deterministic for a given seed;
  /// it currently uses no randomness, so the seed does not change the output).
  unsigned seed = 0;
  /// Metric-space vertex smoothing during optimisation.
  bool smooth = true;
  /// Candidates closer than this (metric length) to an existing point are not inserted.
  double minPointDistance = 0.7;
  /// Lattice spacing of orthogonal placement, in metric units (0.8 puts the axis edge,
  /// face and body diagonals of a Kuhn-split lattice all in [1/sqrt2, sqrt2]).
  double orthogonalSpacing = 0.8;
  /// Weight (fraction of spacing^2) of alternate lattice points in the power cavity test of
  /// orthogonal placement: > 0 splits lattice cells into 4 right-corner tets + 1 regular tet.
  double orthogonalWeight = 0.1;
  /// Orthogonal placement grows its lattice twice when the input is re-placed: the second
  /// time into the optimised first mesh emptied of its interior points (MeshAdapter.h).
  bool refillLattice = true;
  /// A straight orthogonal lattice puts the surface points of walls its rows meet at a right
  /// angle on the rows' traces (LatticeWallTraces.h): right-corner tets against the walls, for
  /// 1-2% of the edges in band.
  bool wallTraces = true;
  /// Surface flips (boundary edge swaps within planar patches, faces coplanar within 2 deg)
  /// during optimisation.
  bool surfaceFlips = true;
  /// Hard cap on live vertices, relative to the predicted count (no runaway).
  double vertexCapFactor = 8.0;
  /// Cap on the points the surface splits make, relative to the surface's predicted count
  /// (SurfaceAdaptation.h): midpoint splits refine isotropically, so a metric far finer
  /// across the surface than along it would otherwise make points without end. 10: the
  /// benchmark and geometry cases make at most 3.4x their prediction before the collapses.
  double surfaceVertexCapFactor = 10.0;
};

} // namespace metricalign
