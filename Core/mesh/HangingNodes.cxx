#include "mesh/HangingNodes.h"

#include "mesh/BoundarySurface.h"
#include "mesh/BoxTree.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace metricalign
{

namespace
{
/// Squared distance from p to triangle (a, b, c): inside its plane's projection, the distance
/// to the plane, else to the nearest edge.
double squaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  auto toSegment = [&](const Vec3& u, const Vec3& v)
  {
    const Vec3 d = v - u;
    const double t = std::clamp((p - u).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    return (u + t * d - p).squaredNorm();
  };
  const Vec3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0)
  {
    const double h = (p - a).dot(n);
    const Vec3 q = p - (h / n2) * n;
    const bool inside = (b - a).cross(q - a).dot(n) >= 0.0 && (c - b).cross(q - b).dot(n) >= 0.0 &&
      (a - c).cross(q - c).dot(n) >= 0.0;
    if (inside)
    {
      return h * h / n2;
    }
  }
  return std::min({ toSegment(a, b), toSegment(b, c), toSegment(c, a) });
}
} // namespace

HangingNodes findHangingNodes(const TetMesh& mesh, double relative)
{
  HangingNodes found;
  const std::vector<std::array<int, 3>> faces =
    extractBoundaryFaces(mesh, buildFaceAdjacency(mesh));
  if (faces.empty())
  {
    return found;
  }
  Box3 all;
  std::vector<char> onBoundary(mesh.points.size(), 0);
  for (const auto& f : faces)
  {
    for (int v : f)
    {
      onBoundary[static_cast<std::size_t>(v)] = 1;
      all.extend(mesh.points[static_cast<std::size_t>(v)]);
    }
  }
  const double tolerance = relative * all.diagonal().norm();
  std::vector<Box3> boxes;
  boxes.reserve(faces.size());
  for (const auto& f : faces)
  {
    Box3 box;
    for (int v : f)
    {
      box.extend(mesh.points[static_cast<std::size_t>(v)]);
    }
    boxes.push_back(Box3(box.min() - Vec3::Constant(tolerance), box.max() + Vec3::Constant(tolerance)));
  }
  const BoxTree tree(boxes);
  const double tolerance2 = tolerance * tolerance;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (!onBoundary[v])
    {
      continue;
    }
    const Vec3& p = mesh.points[v];
    bool hanging = false;
    tree.visitContaining(p,
      [&](int item)
      {
        const auto& f = faces[static_cast<std::size_t>(item)];
        if (std::find(f.begin(), f.end(), static_cast<int>(v)) != f.end())
        {
          return true;
        }
        const Vec3& a = mesh.points[static_cast<std::size_t>(f[0])];
        const Vec3& b = mesh.points[static_cast<std::size_t>(f[1])];
        const Vec3& c = mesh.points[static_cast<std::size_t>(f[2])];
        const bool atCorner = (p - a).squaredNorm() <= tolerance2 ||
          (p - b).squaredNorm() <= tolerance2 || (p - c).squaredNorm() <= tolerance2;
        hanging = !atCorner && squaredDistanceToTriangle(p, a, b, c) <= tolerance2;
        return !hanging;
      });
    if (hanging)
    {
      found.example = found.count++ == 0 ? static_cast<int>(v) : found.example;
    }
  }
  return found;
}

} // namespace metricalign
