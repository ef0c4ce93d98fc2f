/// \file VertexMove.h
/// \brief What moving one vertex may do: its constraint (patch, ridge run, corner, frozen
/// boundary), the worst quality of its ball at a trial position, and the move itself.
/// Shared by the smoothing (Smoothing.h) and the worst-tet repair (WorstTetRepair.h).
#pragma once

#include "adapt/AdaptContext.h"

#include <vector>

namespace metricalign
{

/// Where vertex v may move: anywhere (interior), on its input patch (surface), along the
/// straight ridge run between its two ridge neighbours (ridge); corners and a frozen input
/// boundary never move.
class MoveConstraint
{
public:
  MoveConstraint(
    AdaptContext& ctx, int v, const std::vector<int>& ballV, const std::vector<int>& nbrs)
    : ctx(ctx)
    , kind(ctx.mesh.kind[v])
  {
    const MutableTetMesh& mesh = ctx.mesh;
    if (kind == VertexKind::Corner ||
      (kind != VertexKind::Interior && ctx.options.keepInputBoundary))
    {
      movable = false;
      return;
    }
    if (kind == VertexKind::Ridge)
    {
      for (int j : nbrs)
      {
        if (ctx.boundary.isRidgeEdge(v, j))
        {
          ridgeNbrs.push_back(j);
        }
      }
      movable = ridgeNbrs.size() == 2;
    }
    else if (kind == VertexKind::Surface)
    {
      for (int t : ballV)
      {
        for (int i = 0; i < 4 && tag < 0; ++i)
        {
          if (mesh.tets[t][i] != v && mesh.faceTag[t][i] >= 0)
          {
            tag = mesh.faceTag[t][i];
          }
        }
      }
      movable = tag >= 0;
    }
  }
  bool canMove() const { return movable; }
  /// Ridge neighbours of a ridge vertex (the ends of its straight run).
  const std::vector<int>& ridgeNeighbours() const { return ridgeNbrs; }
  Vec3 apply(const Vec3& p) const
  {
    if (kind == VertexKind::Ridge)
    {
      return closestPointOnSegment(p, ctx.mesh.points[ridgeNbrs[0]], ctx.mesh.points[ridgeNbrs[1]]);
    }
    return kind == VertexKind::Surface ? ctx.boundary.projectToSurface(p, tag) : p;
  }

private:
  AdaptContext& ctx;
  VertexKind kind;
  bool movable = true;
  int tag = -1;
  std::vector<int> ridgeNbrs;
};

/// A vertex's ball, neighbours and move constraint, gathered once for a move attempt.
struct MoveSite
{
  MoveSite(AdaptContext& ctx, int v);
  std::vector<int> ball;
  std::vector<int> neighbours;
  MoveConstraint constraint;
  /// It has a ball and its constraint lets it move.
  bool movable() const { return !ball.empty() && constraint.canMove(); }
};

/// Worst quality cubed of v's ball with v at p (metric m there); stops once at or below
/// `stop3`. With `sum`, adds the qualities (not cubed) of the tets it evaluated.
double worstQualityCubed(AdaptContext& ctx, int v, const std::vector<int>& ballV, const Vec3& p,
  const Metric& m, double stop3, double* sum = nullptr);

/// Moves v to p (metric m) and marks its ball changed.
void moveVertex(
  AdaptContext& ctx, int v, const std::vector<int>& ballV, const Vec3& p, const Metric& m);

} // namespace metricalign
