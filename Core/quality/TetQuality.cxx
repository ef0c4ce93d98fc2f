#include "quality/TetQuality.h"

#include "mesh/MeshEdges.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace metricalign
{

namespace
{

constexpr double kRadToDeg = 57.29577951308232;

/// Per vertex, its 3 angles as (edge a, edge b, opposite edge) local edge ids: the angle
/// between edges a and b at the vertex, whose third side is the opposite edge.
constexpr int kCornerAngles[4][3][3] = { { { 0, 1, 3 }, { 1, 2, 5 }, { 0, 2, 4 } },
  { { 0, 3, 1 }, { 3, 4, 5 }, { 0, 4, 2 } }, { { 1, 3, 0 }, { 3, 5, 4 }, { 1, 5, 2 } },
  { { 2, 4, 0 }, { 4, 5, 3 }, { 2, 5, 1 } } };

} // namespace

std::array<Vec3, 6> tetEdgeVectors(const std::array<Vec3, 4>& p)
{
  std::array<Vec3, 6> d;
  for (int e = 0; e < 6; ++e)
  {
    d[e] = p[kTetEdgeVertices[e][1]] - p[kTetEdgeVertices[e][0]];
  }
  return d;
}

std::array<double, 6> edgeLengthsSquared(const Metric& m, const std::array<Vec3, 6>& edges)
{
  std::array<double, 6> l2;
  for (int e = 0; e < 6; ++e)
  {
    l2[e] = m.lengthSquared(edges[e]);
  }
  return l2;
}

double meanRatio(double volume, double sqrtDetM, const std::array<double, 6>& lengthsSquared)
{
  if (!(volume > 0.0))
  {
    return 0.0;
  }
  double sum = 0.0;
  for (double l2 : lengthsSquared)
  {
    sum += l2;
  }
  const double q = std::cbrt(volume * sqrtDetM / kRegularUnitTetVolume);
  const double result = q * q * 6.0 / sum;
  return std::isfinite(result) ? result : 0.0;
}

double meanRatio(const std::array<Vec3, 4>& p, const Metric& m)
{
  return meanRatio(tetVolume(p[0], p[1], p[2], p[3]), std::sqrt(std::max(0.0, m.determinant())),
    edgeLengthsSquared(m, tetEdgeVectors(p)));
}

double orthogonalityDeviationDeg(const std::array<double, 6>& l2)
{
  std::array<double, 6> inverse;
  for (int e = 0; e < 6; ++e)
  {
    if (!(l2[e] > 0.0))
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    inverse[e] = 1.0 / l2[e];
  }
  // Squared cosines compared directly: one square root at the end instead of twelve.
  double best = std::numeric_limits<double>::infinity();
  for (const auto& corner : kCornerAngles)
  {
    double worst = 0.0;
    for (const auto& angle : corner)
    {
      const double dot2 = l2[angle[0]] + l2[angle[1]] - l2[angle[2]];
      worst = std::max(worst, 0.25 * dot2 * dot2 * inverse[angle[0]] * inverse[angle[1]]);
    }
    best = std::min(best, worst);
  }
  return std::asin(std::min(1.0, std::sqrt(best))) * kRadToDeg;
}

double orthogonalityDeviationDeg(const std::array<Vec3, 4>& p, const Metric& m)
{
  return orthogonalityDeviationDeg(edgeLengthsSquared(m, tetEdgeVectors(p)));
}

} // namespace metricalign
