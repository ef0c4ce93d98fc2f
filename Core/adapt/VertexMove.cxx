#include "adapt/VertexMove.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
std::vector<int> ballOf(MutableTetMesh& mesh, int v)
{
  std::vector<int> ball;
  mesh.ball(v, ball);
  return ball;
}

std::vector<int> neighboursOf(MutableTetMesh& mesh, int v, const std::vector<int>& ball)
{
  std::vector<int> neighbours;
  mesh.neighboursFromBall(v, ball, neighbours);
  return neighbours;
}
} // namespace

MoveSite::MoveSite(AdaptContext& ctx, int v)
  : ball(ballOf(ctx.mesh, v))
  , neighbours(neighboursOf(ctx.mesh, v, ball))
  , constraint(ctx, v, ball, neighbours)
{
}

double worstQualityCubed(AdaptContext& ctx, int v, const std::vector<int>& ballV, const Vec3& p,
  const Metric& m, double stop3, double* sum)
{
  const double sd = std::sqrt(std::max(0.0, m.determinant()));
  double worst3 = 1e300;
  for (int t : ballV)
  {
    const double q3 = ctx.qualityCubed(ctx.mesh.tets[t], v, p, m, sd);
    worst3 = std::min(worst3, q3);
    if (worst3 <= stop3)
    {
      break;
    }
    if (sum)
    {
      *sum += std::cbrt(q3);
    }
  }
  return worst3;
}

void moveVertex(
  AdaptContext& ctx, int v, const std::vector<int>& ballV, const Vec3& p, const Metric& m)
{
  MutableTetMesh& mesh = ctx.mesh;
  mesh.points[v] = p;
  mesh.setMetric(v, m);
  for (int t : ballV)
  {
    mesh.qualityCache[t] = -1.0;
  }
  mesh.touchTets(ballV);
}

} // namespace metricalign
