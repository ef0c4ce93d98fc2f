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

/// Local edge id of the vertex pair (i, j), i != j.
constexpr int kEdgeOfPair[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };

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
  for (double v : l2)
  {
    if (!(v > 0.0))
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
  {
    // The three other vertices j < k < m of vertex i.
    int o[3];
    int n = 0;
    for (int j = 0; j < 4; ++j)
    {
      if (j != i)
      {
        o[n++] = j;
      }
    }
    // Compare squared cosines: one square root at the end instead of twelve.
    double worst = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const int j = o[a];
      const int k = o[(a + 1) % 3];
      const double lij = l2[kEdgeOfPair[i][j]];
      const double lik = l2[kEdgeOfPair[i][k]];
      const double ljk = l2[kEdgeOfPair[j][k]];
      const double dot2 = lij + lik - ljk;
      worst = std::max(worst, dot2 * dot2 / (4.0 * lij * lik));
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
