/// \file CavityInsertion.h
/// \brief Point location by a visibility walk, and metric Delaunay (Bowyer-Watson) insertion
/// of an interior point.
///
/// Cavity: the tets whose circumsphere contains p, grown from the containing tet across
/// untagged faces only (the cavity never crosses the boundary or a region interface). Each
/// tet's sphere is measured in M = (M(p) + mean of its vertices' metrics) / 2, the new point's
/// metric averaged with the tet's. Circumcentre c of tet (x0..x3) in metric M solves
///   2 (x_k - x0)^T M (c - x0) = (x_k - x0)^T M (x_k - x0),  k = 1..3,
/// and p is inside when (p - c)^T M (p - c) < (x0 - c)^T M (x0 - c). The cavity is then shrunk
/// until it is star-shaped from p (every new tet certainly positive) and keeps every vertex.
/// A point within `minDistance` (metric) of a cavity vertex is refused.
/// With vertex weights w (AdaptContext::weight) the test is the power (regular triangulation)
/// version: the orthocentre c solves 2 (x_k - x0)^T M c' = |x_k - x0|_M^2 - (w_k - w0),
/// c' = c - x0, and p (weight w_p) conflicts when |p - x0 - c'|_M^2 - w_p < |c'|_M^2 - w0.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Why an insertion was refused.
enum class InsertStatus
{
  Inserted,
  Outside,  ///< not located inside the domain
  TooClose, ///< within minDistance of an existing point
  Failed    ///< no valid star-shaped cavity
};

/// Tet containing p (walk from `start`), or -1 if the walk leaves the domain.
int locatePoint(MutableTetMesh& mesh, const Vec3& p, int start);

/// Inserts interior point p; `start` is a tet near p. On success *newVertex is its id.
InsertStatus insertPoint(AdaptContext& ctx, const Vec3& p, int start, double minDistance, int* newVertex,
  std::vector<int>* newTets = nullptr, double weight = 0.0);

/// Counts a refused insertion in the stats (too close, or outside / failed).
void countInsertStatus(AdaptStats& stats, InsertStatus s);

} // namespace metricalign
