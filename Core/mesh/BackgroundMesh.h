/// \file BackgroundMesh.h
/// \brief Metric field given at the points of a tetrahedral mesh: point location and
/// log-Euclidean interpolation.
///
/// Interpolation at p in tet (v0..v3) with barycentric weights b_i (sum 1):
///   M(p) = exp( sum_i b_i log M_{v_i} )
/// (logs cached per point at construction). Location: a visibility walk through face adjacency
/// from the caller's hint tet, else from a seed tet of a uniform grid cell; when the walk
/// leaves the domain, cycles or exceeds its step cap, a bounding-box tree over the tets
/// is queried. Points outside the mesh get the nearest point of the boundary surface.
/// All queries are const and thread-safe.
///
/// Speed of random queries is bound by the chain of dependent cache misses (seed cell, tet
/// records of the walk, point records). Internally, points are stored along a Morton curve (ids
/// are mapped back: the public mesh(), tet ids and hints are the caller's), each seed cell
/// carries its seed's neighbours and vertices, and each tet the vertex across each face, so
/// most of the records a query needs are requested before their ids would otherwise be known.
/// Extra memory: 16 bytes per tet and 32 per seed cell (about 4 tets per cell).
/// Construction builds the tet tree on a second thread (std::async) next to the rest.
#pragma once

#include "mesh/BoxTree.h"
#include "mesh/TetMesh.h"
#include "metric/MetricField.h"

#include <array>
#include <cmath>
#include <vector>

namespace metricalign
{

/// \brief Where a point is in a background mesh.
struct PointLocation
{
  int tet = -1; ///< containing tet; for outside points the tet owning the nearest boundary face
  std::array<double, 4>
    bary{};             ///< weights of tet's vertices (of p, or of the nearest boundary point)
  bool inside = false;  ///< p is in the mesh (within a barycentric tolerance of 1e-12)
  bool snapped = false; ///< p is outside but within the snap tolerance of the boundary
  double distance = 0;  ///< distance to the domain, 0 if inside
};

/// \brief Metric field interpolated on a tetrahedral background mesh.
class BackgroundMesh final : public MetricField
{
public:
  /// pointMetrics has one metric per mesh point (throws std::invalid_argument otherwise).
  /// Precomputes log M per point, face adjacency, boundary faces, the seed grid and the trees.
  BackgroundMesh(TetMesh mesh, std::vector<Metric> pointMetrics);

  /// Locates p. hint (in/out, may be nullptr): start tet of the walk, set to the found tet.
  /// snapTolerance < 0 means 1e-6 times the bounding-box diagonal of the mesh.
  /// Outside points: tet/bary describe the nearest boundary point, distance its distance;
  /// snapped tells whether that distance is within the tolerance.
  PointLocation locate(const Vec3& p, int* hint = nullptr, double snapTolerance = -1) const;

  /// Log-Euclidean interpolation at p. Outside the mesh (snapped or far) the metric of the
  /// nearest boundary point is returned. An empty mesh gives the identity metric.
  Metric evaluate(const Vec3& p, int* hint) const override;

  /// Interpolated metric at a location from locate() (identity metric when loc.tet < 0).
  Metric metricAt(const PointLocation& loc) const;

  const TetMesh& mesh() const { return mesh_; }
  const std::vector<Metric>& pointMetrics() const { return metrics_; }
  const std::vector<std::array<int, 4>>& neighbours() const { return neighbours_; }
  /// Diagonal of the bounding box of the mesh points.
  double diagonal() const { return diagonal_; }

  /// Barycentric coordinates of p in tet t; false for a zero-volume tet.
  bool barycentric(int t, const Vec3& p, std::array<double, 4>& bary) const;

private:
  int walk(const Vec3& p, int start, std::array<double, 4>& bary, bool prefetchMetric) const;
  int searchTree(const Vec3& p, std::array<double, 4>& bary) const;
  PointLocation nearestBoundary(const Vec3& p) const;
  /// Seed tet of p's grid cell (-1 if none); starts fetching its neighbours' records and, if
  /// prefetchMetric, its point records.
  int seedTet(const Vec3& p, bool prefetchMetric) const;
  void buildSeedGrid();
  /// Bounding box of every tet, inflated by 1e-10 diagonal (for tetTree_).
  std::vector<Box3> tetBoxes() const;
  void fillEmptySeeds();
  std::size_t gridCell(const Vec3& p) const;

  /// Hot data packed so a walk step touches only its own tet's record: the barycentric map is
  /// precomputed, b_k = rows[k] . (p - origin) for k = 1..3, so no vertex coordinates are
  /// loaded while walking (random queries are bound by cache misses). 128 bytes aligned on 64:
  /// exactly two cache lines, which the CPU fetches as one pair. A zero-volume or non-finite
  /// tet has a NaN rows[0][0] (a valid one never does: finite cross products over a finite
  /// non-zero volume).
  struct alignas(64) TetRecord
  {
    std::array<int, 4> vertices; ///< internal point ids (pointRecords_ order)
    std::array<int, 4> neighbours;
    Vec3 origin;              ///< vertex 0
    std::array<Vec3, 3> rows; ///< (e2 x e3, e3 x e1, e1 x e2) / volume
    bool valid() const { return !std::isnan(rows[0][0]); }
  };
  /// log M at a point (VTK order), one cache line per point. Points are stored along a Morton
  /// curve of their positions, so the 4 records of a tet are usually close in memory.
  struct alignas(64) PointRecord
  {
    std::array<double, 6> log;
  };
  static Metric expOfLogTensor(const Metric& logTensor);
  TetRecord makeTetRecord(const std::array<int, 4>& tet, const std::array<int, 4>& neighbours,
    const std::vector<int>& internalPoint) const;
  /// Internal point id of every mesh point (Morton order of the positions).
  std::vector<int> mortonPointOrder() const;
  PointLocation locate(const Vec3& p, int* hint, double snapTolerance, bool prefetchMetric) const;

  TetMesh mesh_;
  std::vector<Metric> metrics_;
  std::vector<std::array<int, 4>> neighbours_;
  std::vector<TetRecord> tetRecords_;
  std::vector<PointRecord> pointRecords_;
  /// Per tet and local face f: internal id of the vertex of neighbour f opposite the shared
  /// face (-1 on the boundary). A walk stepping through f knows the next tet's 4 vertices
  /// before its record arrives, so the metric's point records are fetched in parallel with it.
  std::vector<std::array<int, 4>> across_;
  /// Boundary faces as (tet, local face).
  std::vector<std::array<int, 2>> boundary_;
  BoxTree tetTree_;
  BoxTree boundaryTree_;
  Box3 bounds_;
  double diagonal_ = 0;
  /// Uniform grid over bounds_: one tet whose centroid is near each cell's centre, or -1.
  std::array<int, 3> gridSize_{ { 1, 1, 1 } };
  Vec3 gridScale_ = Vec3::Zero();
  double gridCellDiagonal_ = 0;
  std::vector<int> seeds_;
  /// Per grid cell, the seed tet's 4 face neighbours and 4 (internal) vertices, copied here so
  /// that their records are requested together with the seed's: a walk's second tet is one of
  /// the neighbours, and a walk ending in the seed needs those point records (one miss less).
  std::vector<std::array<int, 8>> seedRing_;
};

} // namespace metricalign
