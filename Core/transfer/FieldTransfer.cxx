#include "transfer/FieldTransfer.h"

#include <algorithm>
#include <cstdint>

namespace metricalign
{

namespace
{

/// Spreads the low 10 bits of x so that they occupy every third bit.
std::uint32_t spreadBits(std::uint32_t x)
{
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}

} // namespace

std::vector<std::size_t> mortonOrder(const std::vector<Vec3>& points)
{
  std::vector<std::size_t> order(points.size());
  if (points.empty())
  {
    return order;
  }
  Vec3 lo = points[0];
  Vec3 hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  std::vector<std::uint64_t> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vec3 q = ((points[i] - lo).cwiseQuotient(extent) * 1023.0).cwiseMax(0.0).cwiseMin(1023.0);
    const std::uint64_t code = spreadBits(static_cast<std::uint32_t>(q.x())) |
      (spreadBits(static_cast<std::uint32_t>(q.y())) << 1) |
      (spreadBits(static_cast<std::uint32_t>(q.z())) << 2);
    keys[i] = (code << 32) | static_cast<std::uint64_t>(i); // ties keep the input order
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    order[i] = static_cast<std::size_t>(keys[i] & 0xffffffffu);
  }
  return order;
}

TransferMap buildTransferMap(const BackgroundMesh& source, const std::vector<Vec3>& targetPoints,
  const std::vector<Vec3>& targetCellCentroids, ProgressObserver* progress)
{
  TransferMap map;
  const std::size_t np = targetPoints.size();
  const std::size_t total = np + targetCellCentroids.size();
  map.pointVertices.assign(np, { { 0, 0, 0, 0 } });
  map.pointWeights.assign(np, { { 0, 0, 0, 0 } });
  map.cellTets.assign(targetCellCentroids.size(), -1);
  if (source.mesh().tets.empty())
  {
    return map;
  }
  const std::size_t stride = 65536;
  std::size_t done = 0;
  auto tick = [&]()
  {
    if (progress && ++done % stride == 0)
    {
      progress->progress(static_cast<double>(done) / static_cast<double>(total), "field transfer");
      if (progress->shouldAbort())
      {
        throw AbortedError{ "field transfer" };
      }
    }
  };
  int hint = -1;
  for (std::size_t i : mortonOrder(targetPoints))
  {
    tick();
    const PointLocation loc = source.locate(targetPoints[i], &hint);
    if (loc.tet < 0)
    {
      continue;
    }
    map.pointVertices[i] = source.mesh().tets[static_cast<std::size_t>(loc.tet)];
    map.pointWeights[i] = loc.bary;
    map.outsidePoints += !loc.inside && !loc.snapped ? 1 : 0;
    map.maxDistance = std::max(map.maxDistance, loc.distance);
  }
  hint = -1;
  for (std::size_t i : mortonOrder(targetCellCentroids))
  {
    tick();
    const PointLocation loc = source.locate(targetCellCentroids[i], &hint);
    map.cellTets[i] = loc.tet;
    map.outsideCells += loc.tet >= 0 && !loc.inside && !loc.snapped ? 1 : 0;
  }
  return map;
}

void transferPointArray(const TransferMap& map, const double* in, int components, double* out)
{
  const auto nc = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < map.pointVertices.size(); ++i)
  {
    const auto& v = map.pointVertices[i];
    const auto& w = map.pointWeights[i];
    double* o = out + i * nc;
    for (std::size_t c = 0; c < nc; ++c)
    {
      o[c] = w[0] * in[static_cast<std::size_t>(v[0]) * nc + c] +
        w[1] * in[static_cast<std::size_t>(v[1]) * nc + c] +
        w[2] * in[static_cast<std::size_t>(v[2]) * nc + c] +
        w[3] * in[static_cast<std::size_t>(v[3]) * nc + c];
    }
  }
}

void transferCellArray(const TransferMap& map, const std::int64_t* tetToCell, const double* in,
  int components, double* out)
{
  const auto nc = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < map.cellTets.size(); ++i)
  {
    const int t = map.cellTets[i];
    double* o = out + i * nc;
    if (t < 0)
    {
      std::fill(o, o + nc, 0.0);
      continue;
    }
    const auto s = static_cast<std::size_t>(tetToCell ? tetToCell[t] : t);
    std::copy(in + s * nc, in + (s + 1) * nc, o);
  }
}

} // namespace metricalign
