/// \file LatticeWallTraces.h
/// \brief Surface points moved onto the wall traces of a straight lattice's rows and fibres.
///
/// A lattice row that ends against a wall crossing it at a right angle leaves a trace there:
/// the point where the row, continued, meets the wall. Surface points put on those traces make
/// the layer between the wall and the lattice's last nodes a layer of lattice cells, whose
/// tets have right corners like the interior ones; a surface adapted on its own has
/// equilateral triangles there, and the tets touching it have none (measured on cube-linear:
/// 3.5% of the tets touching the boundary had a right corner, 70% of the others).
/// Each trace moves the nearest point of the wall's patch (surface points only: ridges and
/// corners stay) when it is within 0.7 steps and no tet of its ball degenerates, and gives it
/// the trace's lattice weight. The points left between traces (under 0.75 steps from one) are
/// then collapsed onto them, and the wall cells' diagonals flipped to join their heavy traces,
/// so that the lattice's power cavities split the wall layer into right-corner tets like the
/// interior. Deterministic (traces in the given order).
#pragma once

#include "adapt/AdaptContext.h"

#include <vector>

namespace metricalign
{

/// The last lattice node before a wall along one principal direction.
struct LatticeRay
{
  Vec3 from;
  Vec3 direction;      ///< unit (world), the principal direction continued
  int tet = -1;        ///< a tet containing `from`
  double weight = 0.0; ///< power weight of the next lattice node (the trace's; > 0: heavy)
};

/// Where a ray meets a wall within 1.8 steps (`spacing` metric units) within 20 deg of the
/// wall's metric normal: the trace (on the input surface), its distance in steps.
struct WallTrace
{
  bool found = false;
  Vec3 point;
  double steps = 0.0;
  int tet = -1; ///< the tet whose boundary face the ray crosses
  int face = -1;
};
WallTrace traceOnWall(AdaptContext& ctx, const LatticeRay& ray, double spacing);

/// Moves surface points onto the traces of `rays` (traceOnWall) and rebuilds the walls around
/// them as above. Returns the points moved.
std::size_t snapSurfaceToWallTraces(
  AdaptContext& ctx, const std::vector<LatticeRay>& rays, double spacing);

} // namespace metricalign
