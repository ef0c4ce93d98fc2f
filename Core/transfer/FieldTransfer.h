/// \file FieldTransfer.h
/// \brief Carrying point and cell arrays of a source (background) tet mesh over to the points
/// and cells of a target mesh.
///
/// Point arrays: linear (P1) interpolation in the source tet containing the target point,
///   u(p) = sum_i b_i u(v_i),   b the barycentric coordinates of p in tet (v_0..v_3);
/// a target point outside the source mesh takes the value at the nearest point of the source
/// boundary (BackgroundMesh::locate). Exact for fields linear on the source mesh.
/// Cell arrays: the value of the source cell containing the target cell's centroid (nearest
/// boundary tet when outside); callers whose source tets come from split cells map tets back
/// to their parent cells.
/// Speed: target points are located in Morton (Z-curve) order, each walk starting from the tet
/// of the previous point, so consecutive walks are a few steps long.
#pragma once

#include "common/Progress.h"
#include "mesh/BackgroundMesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace metricalign
{

/// \brief Where every target point and cell centroid lies in the source mesh.
struct TransferMap
{
  std::vector<std::array<int, 4>> pointVertices;   ///< source point ids per target point
  std::vector<std::array<double, 4>> pointWeights; ///< their barycentric weights (sum 1)
  std::vector<int> cellTets;     ///< source tet of each target cell centroid (-1: empty source)
  std::size_t outsidePoints = 0; ///< target points farther than the snap tolerance
  std::size_t outsideCells = 0;  ///< target centroids farther than the snap tolerance
  double maxDistance = 0.0;      ///< largest distance of a target point to the source
};

/// Locates the target points and cell centroids in the source. Throws AbortedError when the
/// observer asks to abort. An empty source mesh gives ids -1 and weights 0 (values 0).
TransferMap buildTransferMap(const BackgroundMesh& source, const std::vector<Vec3>& targetPoints,
  const std::vector<Vec3>& targetCellCentroids, ProgressObserver* progress = nullptr);

/// out[i * components + c] = sum_k w_ik in[v_ik * components + c] for every target point i.
/// `out` holds targetPoints.size() * components doubles.
void transferPointArray(const TransferMap& map, const double* in, int components, double* out);

/// out[i * components + c] = in[s_i * components + c] with s_i = tetToCell[cellTets[i]] (or
/// cellTets[i] when tetToCell is nullptr); 0 where no source tet was found.
void transferCellArray(const TransferMap& map, const std::int64_t* tetToCell, const double* in,
  int components, double* out);

/// Visiting order of points along a Z-order curve of their bounding box (10 bits per axis).
std::vector<std::size_t> mortonOrder(const std::vector<Vec3>& points);

} // namespace metricalign
