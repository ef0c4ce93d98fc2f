#include "adapt/BoundaryModel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace metricalign
{

Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (!(l2 > 0.0))
  {
    return a;
  }
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return a + t * ab;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  // Region tests on the barycentric coordinates (vertex, edge and face regions).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

void BoundaryModel::build(MutableTetMesh& mesh, double featureAngleDeg,
  const std::vector<std::array<int, 3>>* faces, const std::vector<int>* tags)
{
  struct BFace
  {
    std::array<int, 3> v;
    Vec3 normal;
    int tet;
    int local;
    int otherTet;
    int otherLocal;
    int tag;
  };
  std::vector<BFace> bf;
  const int nt = static_cast<int>(mesh.tets.size());
  for (int t = 0; t < nt; ++t)
  {
    if (!mesh.alive(t))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int n = mesh.neighbours[t][i];
      const bool boundary = n < 0;
      const bool interface = n >= 0 && mesh.region[n] != mesh.region[t] && t < n;
      if (!boundary && !interface)
      {
        continue;
      }
      std::array<int, 3> f{};
      int k = 0;
      for (int j = 0; j < 4; ++j)
      {
        if (j != i)
        {
          f[k++] = mesh.tets[t][j];
        }
      }
      const Vec3& p0 = mesh.points[f[0]];
      Vec3 nrm = (mesh.points[f[1]] - p0).cross(mesh.points[f[2]] - p0);
      if (nrm.dot(mesh.points[mesh.tets[t][i]] - p0) > 0)
      {
        nrm = -nrm;
      }
      const double len = nrm.norm();
      if (len > 0)
      {
        nrm /= len;
      }
      int ol = -1;
      if (n >= 0)
      {
        for (int j = 0; j < 4; ++j)
        {
          if (mesh.neighbours[n][j] == t)
          {
            ol = j;
          }
        }
      }
      bf.push_back({ f, nrm, t, i, n, ol, -1 });
    }
  }
  // Input tags by sorted vertex triple.
  std::map<std::array<int, 3>, int> inputTag;
  int maxTag = -1;
  if (faces && tags && faces->size() == tags->size())
  {
    for (std::size_t k = 0; k < faces->size(); ++k)
    {
      const auto& f = (*faces)[k];
      inputTag[sortedKey(f[0], f[1], f[2])] = (*tags)[k];
      maxTag = std::max(maxTag, (*tags)[k]);
    }
    for (BFace& f : bf)
    {
      auto it = inputTag.find(sortedKey(f.v[0], f.v[1], f.v[2]));
      if (it != inputTag.end())
      {
        f.tag = it->second;
      }
    }
  }
  // Edge -> boundary faces.
  std::vector<std::pair<std::uint64_t, int>> edgeFaces;
  edgeFaces.reserve(bf.size() * 3);
  for (std::size_t k = 0; k < bf.size(); ++k)
  {
    for (int e = 0; e < 3; ++e)
    {
      edgeFaces.push_back({ edgeKey(bf[k].v[e], bf[k].v[(e + 1) % 3]), static_cast<int>(k) });
    }
  }
  std::sort(edgeFaces.begin(), edgeFaces.end());
  const double cosFeature = std::cos(featureAngleDeg * M_PI / 180.0);
  ridgeEdges.clear();
  nonManifoldEdges.clear();
  std::vector<std::vector<int>> faceNbr(bf.size());
  for (std::size_t s = 0; s < edgeFaces.size();)
  {
    std::size_t e = s + 1;
    while (e < edgeFaces.size() && edgeFaces[e].first == edgeFaces[s].first)
    {
      ++e;
    }
    bool ridge = e - s != 2;
    int domainFaces = 0;
    for (std::size_t k = s; k < e; ++k)
    {
      domainFaces += bf[edgeFaces[k].second].otherTet < 0 ? 1 : 0;
    }
    if (domainFaces > 2)
    {
      nonManifoldEdges.insert(edgeFaces[s].first);
    }
    if (!ridge)
    {
      const BFace& f1 = bf[edgeFaces[s].second];
      const BFace& f2 = bf[edgeFaces[s + 1].second];
      ridge = f1.normal.dot(f2.normal) < cosFeature || f1.tag != f2.tag;
      if (!ridge)
      {
        faceNbr[edgeFaces[s].second].push_back(edgeFaces[s + 1].second);
        faceNbr[edgeFaces[s + 1].second].push_back(edgeFaces[s].second);
      }
    }
    if (ridge)
    {
      ridgeEdges.insert(edgeFaces[s].first);
    }
    s = e;
  }
  // Patches: untagged faces get connected-component ids past the input tags.
  int nextTag = maxTag + 1;
  for (std::size_t k = 0; k < bf.size(); ++k)
  {
    if (bf[k].tag >= 0)
    {
      continue;
    }
    std::vector<int> stack{ static_cast<int>(k) };
    bf[k].tag = nextTag;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for (int g : faceNbr[f])
      {
        if (bf[g].tag < 0)
        {
          bf[g].tag = nextTag;
          stack.push_back(g);
        }
      }
    }
    ++nextTag;
  }
  // Write tags on both sides, store geometry.
  tris.clear();
  triTag.clear();
  for (const BFace& f : bf)
  {
    mesh.faceTag[f.tet][f.local] = f.tag;
    if (f.otherTet >= 0)
    {
      mesh.faceTag[f.otherTet][f.otherLocal] = f.tag;
    }
    tris.push_back({ { mesh.points[f.v[0]], mesh.points[f.v[1]], mesh.points[f.v[2]] } });
    triTag.push_back(f.tag);
    for (int j = 0; j < 3; ++j)
    {
      mesh.kind[f.v[j]] = VertexKind::Surface;
    }
  }
  // Ridge vertices and corners.
  std::vector<std::vector<int>> ridgeNbr(mesh.points.size());
  std::vector<std::uint64_t> sortedRidges(ridgeEdges.begin(), ridgeEdges.end());
  std::sort(sortedRidges.begin(), sortedRidges.end());
  segs.clear();
  for (std::uint64_t key : sortedRidges)
  {
    const int a = static_cast<int>(key >> 32);
    const int b = static_cast<int>(key & 0xffffffffu);
    ridgeNbr[a].push_back(b);
    ridgeNbr[b].push_back(a);
    segs.push_back({ { mesh.points[a], mesh.points[b] } });
  }
  // A boundary vertex whose tets form several fans (on a non-manifold edge or vertex) is
  // frozen: the operators see one fan through the adjacency walk, and moving, collapsing or
  // splitting from one fan would leave the others behind (duplicate points, flat tets).
  std::vector<int> incident(mesh.points.size(), 0);
  for (int t = 0; t < nt; ++t)
  {
    if (mesh.alive(t))
    {
      for (int v : mesh.tets[t])
      {
        ++incident[v];
      }
    }
  }
  std::vector<int> ballV;
  corners.clear();
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const auto& r = ridgeNbr[v];
    bool severalFans = false;
    if (mesh.kind[v] != VertexKind::Interior)
    {
      mesh.ball(static_cast<int>(v), ballV);
      severalFans = static_cast<int>(ballV.size()) != incident[v];
    }
    if (r.empty() && !severalFans)
    {
      continue;
    }
    bool corner = severalFans || r.size() != 2;
    if (!corner)
    {
      // Any turn of an input ridge polyline is kept exactly: ridge points then only move
      // along straight runs, so ridge edges stay on the input ridge (no chords).
      const Vec3 d1 = (mesh.points[v] - mesh.points[r[0]]).normalized();
      const Vec3 d2 = (mesh.points[r[1]] - mesh.points[v]).normalized();
      corner = d1.dot(d2) < cosFeature || d1.cross(d2).norm() > kRidgeTurnTolerance;
    }
    mesh.kind[v] = corner ? VertexKind::Corner : VertexKind::Ridge;
    if (corner)
    {
      corners.push_back(static_cast<int>(v));
    }
  }
  buildSearchTrees();
}

void BoundaryModel::renumberVertices(const std::vector<int>& newVertexId)
{
  auto renumberEdges = [&](std::unordered_set<std::uint64_t>& edges)
  {
    std::unordered_set<std::uint64_t> out;
    out.reserve(edges.size());
    for (std::uint64_t key : edges)
    {
      const int a = newVertexId[static_cast<std::size_t>(key >> 32)];
      const int b = newVertexId[static_cast<std::size_t>(key & 0xffffffffu)];
      if (a >= 0 && b >= 0)
      {
        out.insert(edgeKey(a, b));
      }
    }
    edges.swap(out);
  };
  renumberEdges(ridgeEdges);
  renumberEdges(nonManifoldEdges);
  std::vector<int> kept;
  for (int c : corners)
  {
    if (newVertexId[c] >= 0)
    {
      kept.push_back(newVertexId[c]);
    }
  }
  corners.swap(kept);
}

void BoundaryModel::buildSearchTrees()
{
  lo = Vec3::Constant(std::numeric_limits<double>::max());
  hi = -lo;
  for (const auto& t : tris)
  {
    for (const Vec3& p : t)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (tris.empty())
  {
    lo = hi = Vec3::Zero();
  }
  patchTags = triTag;
  std::sort(patchTags.begin(), patchTags.end());
  patchTags.erase(std::unique(patchTags.begin(), patchTags.end()), patchTags.end());
  patchTriangles.assign(patchTags.size(), {});
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    patchTriangles[patchIndex(triTag[i])].push_back(static_cast<int>(i));
  }
  patchTrees.clear();
  for (const std::vector<int>& ids : patchTriangles)
  {
    std::vector<Box3> boxes;
    boxes.reserve(ids.size());
    for (int i : ids)
    {
      Box3 box(tris[i][0]);
      box.extend(tris[i][1]);
      box.extend(tris[i][2]);
      boxes.push_back(box);
    }
    patchTrees.emplace_back(boxes);
  }
  std::vector<Box3> segBoxes;
  segBoxes.reserve(segs.size());
  for (const auto& s : segs)
  {
    Box3 box(s[0]);
    box.extend(s[1]);
    segBoxes.push_back(box);
  }
  ridgeTree = BoxTree(segBoxes);
}

std::size_t BoundaryModel::patchIndex(int tag) const
{
  const auto it = std::lower_bound(patchTags.begin(), patchTags.end(), tag);
  return it != patchTags.end() && *it == tag ? static_cast<std::size_t>(it - patchTags.begin())
                                             : patchTags.size();
}

namespace
{
/// The point of the tree's items nearest p (p itself for an empty tree); closestPoint(item)
/// gives the item's point nearest p.
template <class ClosestPoint>
Vec3 nearestPoint(const BoxTree& tree, const Vec3& p, ClosestPoint closestPoint)
{
  Vec3 best = p;
  double best2 = std::numeric_limits<double>::infinity();
  tree.nearest(p,
    [&](int item)
    {
      const Vec3 q = closestPoint(item);
      const double d2 = (q - p).squaredNorm();
      if (d2 < best2)
      {
        best2 = d2;
        best = q;
      }
      return d2;
    });
  return best;
}
} // namespace

Vec3 BoundaryModel::projectToSurface(const Vec3& p, int tag) const
{
  const std::size_t k = patchIndex(tag);
  if (k == patchTags.size())
  {
    return p;
  }
  const std::vector<int>& ids = patchTriangles[k];
  return nearestPoint(patchTrees[k], p,
    [&](int item)
    {
      const auto& t = tris[ids[item]];
      return closestPointOnTriangle(p, t[0], t[1], t[2]);
    });
}

Vec3 BoundaryModel::projectToRidge(const Vec3& p) const
{
  return nearestPoint(
    ridgeTree, p, [&](int item) { return closestPointOnSegment(p, segs[item][0], segs[item][1]); });
}

} // namespace metricalign
