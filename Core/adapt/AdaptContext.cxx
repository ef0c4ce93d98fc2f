#include "adapt/AdaptContext.h"

#include "adapt/Predicates.h"

#include <cmath>

namespace metricalign
{

namespace
{
/// Normalised metric volume V sqrt(det M) / V_eq and (1/6) sum of squared metric edge lengths
/// in one vertex metric M: Q^3 = vm^2 / s6^3.
struct MeanRatioTerms
{
  double vm = 0.0;
  double s6 = 0.0;
  bool sound() const { return vm > 0.0 && s6 > 0.0; }
  double cubed() const { return sound() ? vm * vm / (s6 * s6 * s6) : 0.0; }
  double meanRatio() const { return sound() ? std::cbrt(vm * vm) / s6 : 0.0; }
};

/// The terms in M_max, or in the worst of the metrics tied with it (kTiedSqrtDetRatio) when
/// `tied`; {0, 0} when the tet is not certainly positive or flat.
MeanRatioTerms meanRatioTerms(const std::array<const Vec3*, 4>& p,
  const std::array<const Metric*, 4>& m, const std::array<double, 4>& sqrtDet, bool tied = true)
{
  // One pass over the six edge vectors: the certified sign (isSoundTet's orient3dSign with
  // a = p0), the flatness test and the metric lengths share them (the quality is evaluated
  // for every candidate tet of every swap, split, collapse and move).
  const Vec3& a = *p[0];
  const double bx = (*p[1])[0] - a[0], by = (*p[1])[1] - a[1], bz = (*p[1])[2] - a[2];
  const double cx = (*p[2])[0] - a[0], cy = (*p[2])[1] - a[1], cz = (*p[2])[2] - a[2];
  const double dx = (*p[3])[0] - a[0], dy = (*p[3])[1] - a[1], dz = (*p[3])[2] - a[2];
  const double cydz = cy * dz, czdy = cz * dy;
  const double czdx = cz * dx, cxdz = cx * dz;
  const double cxdy = cx * dy, cydx = cy * dx;
  const double det = bx * (cydz - czdy) + by * (czdx - cxdz) + bz * (cxdy - cydx);
  const double permanent = std::abs(bx) * (std::abs(cydz) + std::abs(czdy)) +
    std::abs(by) * (std::abs(czdx) + std::abs(cxdz)) +
    std::abs(bz) * (std::abs(cxdy) + std::abs(cydx));
  if (!(det > orient3dErrorBound(permanent)))
  {
    return {};
  }
  const double ex[6] = { bx, cx, dx, cx - bx, dx - bx, dx - cx };
  const double ey[6] = { by, cy, dy, cy - by, dy - by, dy - cy };
  const double ez[6] = { bz, cz, dz, cz - bz, dz - bz, dz - cz };
  // sum_e e^T M e = sum_jk M_jk S_jk with S = sum_e e e^T: six products per metric once S is
  // known, so scoring a tet in all four vertex metrics costs what one did edge by edge.
  double l2 = 0.0;
  double sxx = 0.0, syy = 0.0, szz = 0.0, sxy = 0.0, syz = 0.0, sxz = 0.0;
  for (int e = 0; e < 6; ++e)
  {
    const double xx = ex[e] * ex[e], yy = ey[e] * ey[e], zz = ez[e] * ez[e];
    l2 = std::max(l2, xx + yy + zz);
    sxx += xx;
    syy += yy;
    szz += zz;
    sxy += ex[e] * ey[e];
    syz += ey[e] * ez[e];
    sxz += ex[e] * ez[e];
  }
  const double vol = det / 6.0;
  if (!(vol >= kFlatTetRatio * l2 * std::sqrt(l2)))
  {
    return {};
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
  {
    if (sqrtDet[i] > sqrtDet[best])
    {
      best = i;
    }
  }
  constexpr double veq = 0.11785113019775792;
  auto termsIn = [&](int k)
  {
    const Metric& M = *m[k];
    const double sum =
      M[0] * sxx + M[1] * syy + M[2] * szz + 2.0 * (M[3] * sxy + M[4] * syz + M[5] * sxz);
    return MeanRatioTerms{ vol * sqrtDet[k] / veq, sum / 6.0 };
  };
  MeanRatioTerms worst = termsIn(best);
  if (!tied)
  {
    return worst;
  }
  double worstCubed = worst.cubed();
  for (int i = 0; i < 4; ++i)
  {
    if (i != best && sqrtDet[i] >= kTiedSqrtDetRatio * sqrtDet[best])
    {
      const MeanRatioTerms t = termsIn(i);
      if (t.cubed() < worstCubed)
      {
        worst = t;
        worstCubed = t.cubed();
      }
    }
  }
  return worst;
}

/// The terms of the mesh's tet with vertex ids v.
MeanRatioTerms tetTerms(const MutableTetMesh& mesh, const std::array<int, 4>& v, bool tied)
{
  return meanRatioTerms(
    { { &mesh.points[v[0]], &mesh.points[v[1]], &mesh.points[v[2]], &mesh.points[v[3]] } },
    { { &mesh.metrics[v[0]], &mesh.metrics[v[1]], &mesh.metrics[v[2]], &mesh.metrics[v[3]] } },
    { { mesh.sqrtDet[v[0]], mesh.sqrtDet[v[1]], mesh.sqrtDet[v[2]], mesh.sqrtDet[v[3]] } }, tied);
}
} // namespace

double AdaptContext::quality(const std::array<const Vec3*, 4>& p,
  const std::array<const Metric*, 4>& m, const std::array<double, 4>& sqrtDet)
{
  return meanRatioTerms(p, m, sqrtDet).meanRatio();
}

double AdaptContext::qualityCubed(const std::array<int, 4>& v) const
{
  return tetTerms(mesh, v, true).cubed();
}

double AdaptContext::quality(const std::array<int, 4>& v) const
{
  return tetTerms(mesh, v, true).meanRatio();
}

double AdaptContext::ugawgQuality(const std::array<int, 4>& v) const
{
  return tetTerms(mesh, v, false).meanRatio();
}

double AdaptContext::quality(
  const std::array<int, 4>& v, int moved, const Vec3& p, const Metric& m, double sqrtDetM) const
{
  const double q3 = qualityCubed(v, moved, p, m, sqrtDetM);
  return q3 > 0.0 ? std::cbrt(q3) : 0.0;
}

double AdaptContext::qualityCubed(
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
  return meanRatioTerms(pp, mm, dd).cubed();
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

void AdaptContext::countVertexBudget()
{
  std::size_t live = 0;
  for (int t : mesh.vertexTet)
  {
    live += t >= 0 ? 1 : 0;
  }
  const std::size_t left = maxVertices > live ? maxVertices - live : 0;
  // Below 1% left the cap counts as reached: near it, a recount per few insertions would cost
  // O(vertices) each.
  vertexIdLimit = mesh.points.size() + (left * 100 >= maxVertices ? left : 0);
  idsAtLastCount = mesh.points.size();
  clockAtLastCount = mesh.changeClock;
}

} // namespace metricalign
