#include "adapt/AdaptContext.h"

#include "adapt/Predicates.h"

#include <cmath>

namespace metricalign
{

double AdaptContext::quality(const std::array<const Vec3*, 4>& p, const std::array<const Metric*, 4>& m,
  const std::array<double, 4>& sqrtDet)
{
  if (!isSoundTet(*p[0], *p[1], *p[2], *p[3]))
  {
    return 0.0;
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
  {
    if (sqrtDet[i] > sqrtDet[best])
    {
      best = i;
    }
  }
  const Metric& M = *m[best];
  const double vol = tetVolume(*p[0], *p[1], *p[2], *p[3]);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      sum += M.lengthSquared(*p[j] - *p[i]);
    }
  }
  constexpr double veq = 0.11785113019775792;
  const double vm = vol * sqrtDet[best] / veq;
  if (!(vm > 0.0) || !(sum > 0.0))
  {
    return 0.0;
  }
  return std::cbrt(vm * vm) / (sum / 6.0);
}

double AdaptContext::quality(const std::array<int, 4>& v) const
{
  return quality({ { &mesh.points[v[0]], &mesh.points[v[1]], &mesh.points[v[2]], &mesh.points[v[3]] } },
    { { &mesh.metrics[v[0]], &mesh.metrics[v[1]], &mesh.metrics[v[2]], &mesh.metrics[v[3]] } },
    { { mesh.sqrtDet[v[0]], mesh.sqrtDet[v[1]], mesh.sqrtDet[v[2]], mesh.sqrtDet[v[3]] } });
}

double AdaptContext::quality(
  const std::array<int, 4>& v, int moved, const Vec3& p, const Metric& m, double sqrtDetM) const
{
  std::array<const Vec3*, 4> pp{};
  std::array<const Metric*, 4> mm{};
  std::array<double, 4> dd{};
  for (int i = 0; i < 4; ++i)
  {
    if (v[i] == moved)
    {
      pp[i] = &p;
      mm[i] = &m;
      dd[i] = sqrtDetM;
    }
    else
    {
      pp[i] = &mesh.points[v[i]];
      mm[i] = &mesh.metrics[v[i]];
      dd[i] = mesh.sqrtDet[v[i]];
    }
  }
  return quality(pp, mm, dd);
}

double AdaptContext::edgeLength(int a, int b) const
{
  return metricalign::edgeLength(mesh.metrics[a], mesh.metrics[b], mesh.points[b] - mesh.points[a]);
}

double AdaptContext::distance(const Vec3& p, const Metric& m, int b) const
{
  return metricalign::edgeLength(m, mesh.metrics[b], mesh.points[b] - p);
}

int AdaptContext::surfaceTag(int v)
{
  mesh.ball(v, scratch);
  for (int t : scratch)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.tets[t][i] != v && mesh.faceTag[t][i] >= 0)
      {
        return mesh.faceTag[t][i];
      }
    }
  }
  return -1;
}

} // namespace metricalign
