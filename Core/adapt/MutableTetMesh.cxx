#include "adapt/MutableTetMesh.h"

#include "adapt/EdgeSet.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
std::array<int, 3> faceVerts(const std::array<int, 4>& t, int i)
{
  std::array<int, 3> f{};
  int k = 0;
  for (int j = 0; j < 4; ++j)
  {
    if (j != i)
    {
      f[k++] = t[j];
    }
  }
  return f;
}

/// Equality of two face keys, field by field (see KeyThenTet).
bool sameKey(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/// Face sides by key (lexicographic), then by tet. Field by field: std::array's operators
/// compare through memcmp, and this sort took over half of a coarsening run (a 50^3 box's
/// 117k interior points collapsed away: cleanup 10.1 -> 6.5 s). A function object, so that
/// std::sort inlines it.
struct KeyThenTet
{
  template <class Side>
  bool operator()(const Side& a, const Side& b) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (a.key[k] != b.key[k])
      {
        return a.key[k] < b.key[k];
      }
    }
    return a.tet < b.tet;
  }
};
} // namespace

std::array<int, 3> MutableTetMesh::faceKey(int t, int i) const
{
  const std::array<int, 3> f = faceVerts(tets[t], i);
  return sortedKey(f[0], f[1], f[2]);
}

unsigned MutableTetMesh::nextStamp()
{
  if (tetStamp.size() < tets.size())
  {
    tetStamp.resize(tets.size(), 0);
  }
  ++stamp;
  if (stamp == 0)
  {
    std::fill(tetStamp.begin(), tetStamp.end(), 0);
    stamp = 1;
  }
  return stamp;
}

bool MutableTetMesh::build(const std::vector<Vec3>& pts,
  const std::vector<std::array<int, 4>>& tetsIn, const std::vector<int>* tetRegion)
{
  points = pts;
  metrics.assign(points.size(), Metric());
  sqrtDet.assign(points.size(), 1.0);
  kind.assign(points.size(), VertexKind::Interior);
  vertexTet.assign(points.size(), -1);
  vertexChange.assign(points.size(), 1);
  changeClock = 1;
  tets = tetsIn;
  const std::size_t n = tets.size();
  neighbours.assign(n, { { -1, -1, -1, -1 } });
  faceTag.assign(n, { { -1, -1, -1, -1 } });
  region.assign(n, 0);
  qualityCache.assign(n, -1.0);
  tetChange.assign(n, 1);
  if (tetRegion && tetRegion->size() == n)
  {
    region = *tetRegion;
  }
  freeTets.clear();
  struct Side
  {
    std::array<int, 3> key;
    int tet;
    int local;
  };
  std::vector<Side> all;
  all.reserve(4 * n);
  for (std::size_t t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      all.push_back({ faceKey(static_cast<int>(t), i), static_cast<int>(t), i });
      vertexTet[tets[t][i]] = static_cast<int>(t);
    }
  }
  std::sort(all.begin(), all.end(), KeyThenTet{});
  bool manifold = true;
  for (std::size_t s = 0; s < all.size();)
  {
    std::size_t e = s + 1;
    while (e < all.size() && sameKey(all[e].key, all[s].key))
    {
      ++e;
    }
    if (e - s == 2)
    {
      neighbours[all[s].tet][all[s].local] = all[s + 1].tet;
      neighbours[all[s + 1].tet][all[s + 1].local] = all[s].tet;
    }
    else if (e - s > 2)
    {
      manifold = false;
    }
    s = e;
  }
  return manifold;
}

bool MutableTetMesh::checkConsistency(std::string* why) const
{
  auto fail = [&](const std::string& m)
  {
    if (why)
    {
      *why = m;
    }
    return false;
  };
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
  {
    if (!alive(t))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int n = neighbours[t][i];
      if (n < 0)
      {
        if (faceTag[t][i] < 0)
        {
          return fail("untagged boundary face at tet " + std::to_string(t));
        }
        continue;
      }
      if (!alive(n))
      {
        return fail("tet " + std::to_string(t) + " points to dead tet " + std::to_string(n));
      }
      int back = -1;
      for (int j = 0; j < 4; ++j)
      {
        if (neighbours[n][j] == t)
        {
          back = j;
        }
      }
      if (back < 0 || faceKey(n, back) != faceKey(t, i))
      {
        return fail(
          "asymmetric adjacency between tets " + std::to_string(t) + " and " + std::to_string(n));
      }
      if ((faceTag[t][i] >= 0) != (faceTag[n][back] >= 0))
      {
        return fail("face tagged on one side only at tet " + std::to_string(t));
      }
    }
  }
  for (int v = 0; v < static_cast<int>(vertexTet.size()); ++v)
  {
    const int t = vertexTet[v];
    if (t >= 0 && (!alive(t) || localIndex(t, v) < 0))
    {
      return fail("vertexTet of " + std::to_string(v) + " is stale");
    }
  }
  return true;
}

int MutableTetMesh::addVertex(const Vec3& p, const Metric& m, VertexKind k)
{
  points.push_back(p);
  metrics.push_back(m);
  sqrtDet.push_back(std::sqrt(std::max(0.0, m.determinant())));
  kind.push_back(k);
  vertexTet.push_back(-1);
  vertexChange.push_back(++changeClock);
  return static_cast<int>(points.size()) - 1;
}

void MutableTetMesh::popVertex()
{
  points.pop_back();
  metrics.pop_back();
  sqrtDet.pop_back();
  kind.pop_back();
  vertexTet.pop_back();
  vertexChange.pop_back();
}

void MutableTetMesh::touchTets(const std::vector<int>& tetIds)
{
  ++changeClock;
  for (int t : tetIds)
  {
    tetChange[t] = changeClock;
    for (int v : tets[t])
    {
      vertexChange[v] = changeClock;
    }
  }
}

void MutableTetMesh::setMetric(int v, const Metric& m)
{
  metrics[v] = m;
  sqrtDet[v] = std::sqrt(std::max(0.0, m.determinant()));
}

void MutableTetMesh::ball(int v, std::vector<int>& out)
{
  out.clear();
  const int start = vertexTet[v];
  if (start < 0)
  {
    return;
  }
  const unsigned s = nextStamp();
  out.push_back(start);
  tetStamp[start] = s;
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    const int t = out[k];
    const int lv = localIndex(t, v);
    for (int i = 0; i < 4; ++i)
    {
      if (i == lv)
      {
        continue;
      }
      const int n = neighbours[t][i];
      if (n >= 0 && tetStamp[n] != s)
      {
        tetStamp[n] = s;
        out.push_back(n);
      }
    }
  }
}

void MutableTetMesh::shell(int a, int b, std::vector<int>& out)
{
  std::vector<int>& tmp = scratchBall;
  ball(a, tmp);
  out.clear();
  for (int t : tmp)
  {
    if (localIndex(t, b) >= 0)
    {
      out.push_back(t);
    }
  }
}

void MutableTetMesh::shellFrom(int start, int a, int b, std::vector<int>& out)
{
  out.clear();
  const unsigned s = nextStamp();
  out.push_back(start);
  tetStamp[start] = s;
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    const int t = out[k];
    for (int i = 0; i < 4; ++i)
    {
      const int v = tets[t][i];
      if (v == a || v == b)
      {
        continue; // only the two faces containing both a and b
      }
      const int n = neighbours[t][i];
      if (n >= 0 && tetStamp[n] != s)
      {
        tetStamp[n] = s;
        out.push_back(n);
      }
    }
  }
}

void MutableTetMesh::vertexNeighbours(int v, std::vector<int>& out)
{
  ball(v, scratchBall);
  neighboursFromBall(v, scratchBall, out);
}

void MutableTetMesh::neighboursFromBall(
  int v, const std::vector<int>& b, std::vector<int>& out) const
{
  out.clear();
  // Deduplicated by a visit mark first, so only the distinct neighbours are sorted.
  if (vertexMark.size() < points.size())
  {
    vertexMark.resize(points.size(), 0);
  }
  if (++vertexMarkStamp == 0)
  {
    std::fill(vertexMark.begin(), vertexMark.end(), 0);
    vertexMarkStamp = 1;
  }
  for (int t : b)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int w = tets[t][i];
      if (w != v && vertexMark[w] != vertexMarkStamp)
      {
        vertexMark[w] = vertexMarkStamp;
        out.push_back(w);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

void MutableTetMesh::edges(std::vector<std::array<int, 2>>& out) const
{
  // Each edge is seen from about five tets: deduplicated by hashing, only distinct keys sorted.
  std::vector<std::uint64_t> keys;
  EdgeSet seen;
  seen.reset(liveTetCount() * 6 / 5 + 16);
  for (const auto& t : tets)
  {
    if (t[0] < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const int a = std::min(t[i], t[j]);
        const int b = std::max(t[i], t[j]);
        const std::uint64_t k =
          (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
        if (seen.insert(k))
        {
          keys.push_back(k);
        }
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  out.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    out[k] = { { static_cast<int>(keys[k] >> 32), static_cast<int>(keys[k] & 0xffffffffu) } };
  }
}

int MutableTetMesh::allocTet()
{
  if (!freeTets.empty())
  {
    const int t = freeTets.back();
    freeTets.pop_back();
    return t;
  }
  tets.push_back({ { -1, -1, -1, -1 } });
  neighbours.push_back({ { -1, -1, -1, -1 } });
  faceTag.push_back({ { -1, -1, -1, -1 } });
  region.push_back(0);
  qualityCache.push_back(-1.0);
  tetChange.push_back(0);
  return static_cast<int>(tets.size()) - 1;
}

bool MutableTetMesh::matchFaces(
  const std::vector<int>& removed, const std::vector<NewTet>& added, bool splitsBoundary)
{
  const unsigned s = nextStamp();
  for (int t : removed)
  {
    tetStamp[t] = s;
  }
  sides.clear();
  outer.clear();
  for (int t : removed)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int n = neighbours[t][i];
      if (n >= 0 && tetStamp[n] == s)
      {
        continue;
      }
      const int lo = n >= 0 ? localIndex(n, tets[t][i]) : -1;
      (void)lo;
      // The outside tet's local face is the one whose neighbour is t.
      int ol = -1;
      if (n >= 0)
      {
        for (int j = 0; j < 4; ++j)
        {
          if (neighbours[n][j] == t)
          {
            ol = j;
            break;
          }
        }
      }
      outer.push_back({ n, ol, faceTag[t][i], region[t] });
      sides.push_back({ faceKey(t, i), ~static_cast<int>(outer.size() - 1), i });
    }
  }
  for (std::size_t k = 0; k < added.size(); ++k)
  {
    const auto& v = added[k].v;
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f = faceVerts(v, i);
      sides.push_back({ sortedKey(f[0], f[1], f[2]), static_cast<int>(k), i });
    }
  }
  std::sort(sides.begin(), sides.end(), KeyThenTet{});
  for (std::size_t a = 0; a < sides.size();)
  {
    std::size_t e = a + 1;
    while (e < sides.size() && sameKey(sides[e].key, sides[a].key))
    {
      ++e;
    }
    const std::size_t count = e - a;
    if (count > 2)
    {
      return false;
    }
    if (count == 1 && sides[a].tet < 0 && !(splitsBoundary && outer[~sides[a].tet].outsideTet < 0))
    {
      return false; // an outer face left uncovered
    }
    if (count == 2 && sides[a].tet < 0 && sides[a + 1].tet < 0)
    {
      return false;
    }
    a = e;
  }
  return true;
}

void MutableTetMesh::commit(const std::vector<int>& removed, const std::vector<NewTet>& added,
  const std::vector<int>& pendingTags)
{
  ++changeClock;
  for (int t : removed)
  {
    for (int i = 0; i < 4; ++i)
    {
      vertexTet[tets[t][i]] = -1;
      vertexChange[tets[t][i]] = changeClock;
    }
    tets[t] = { { -1, -1, -1, -1 } };
    freeTets.push_back(t);
  }
  slots.resize(added.size());
  for (std::size_t k = added.size(); k-- > 0;)
  {
    slots[k] = allocTet();
  }
  if (tetStamp.size() < tets.size())
  {
    tetStamp.resize(tets.size(), 0);
  }
  for (std::size_t k = 0; k < added.size(); ++k)
  {
    const int t = slots[k];
    tets[t] = added[k].v;
    region[t] = added[k].region;
    qualityCache[t] = -1.0;
    tetChange[t] = changeClock;
    neighbours[t] = { { -1, -1, -1, -1 } };
    for (int i = 0; i < 4; ++i)
    {
      faceTag[t][i] = pendingTags[k * 4 + i];
      vertexTet[added[k].v[i]] = t;
      vertexChange[added[k].v[i]] = changeClock;
    }
  }
  for (std::size_t a = 0; a < sides.size();)
  {
    std::size_t e = a + 1;
    while (e < sides.size() && sameKey(sides[e].key, sides[a].key))
    {
      ++e;
    }
    if (e - a == 2)
    {
      const FaceSide& x = sides[a];
      const FaceSide& y = sides[a + 1];
      // Sorted by tet index: an outer side (negative) always comes first.
      if (x.tet < 0)
      {
        const OuterFace& o = outer[~x.tet];
        const int t = slots[y.tet];
        neighbours[t][y.local] = o.outsideTet;
        faceTag[t][y.local] = o.tag;
        if (o.outsideTet >= 0)
        {
          neighbours[o.outsideTet][o.outsideLocal] = t;
        }
      }
      else
      {
        const int t1 = slots[x.tet];
        const int t2 = slots[y.tet];
        neighbours[t1][x.local] = t2;
        neighbours[t2][y.local] = t1;
      }
    }
    a = e;
  }
}

void MutableTetMesh::renumber(const std::vector<int>& newVertexId, const std::vector<int>& tetOrder)
{
  std::size_t nv = 0;
  for (int id : newVertexId)
  {
    nv = std::max(nv, static_cast<std::size_t>(id + 1));
  }
  std::vector<int> newTetId(tets.size(), -1);
  for (std::size_t i = 0; i < tetOrder.size(); ++i)
  {
    newTetId[tetOrder[i]] = static_cast<int>(i);
  }
  auto permuteVertices = [&](auto& values)
  {
    std::remove_reference_t<decltype(values)> out(nv);
    for (std::size_t v = 0; v < newVertexId.size(); ++v)
    {
      if (newVertexId[v] >= 0)
      {
        out[newVertexId[v]] = values[v];
      }
    }
    values.swap(out);
  };
  permuteVertices(points);
  permuteVertices(metrics);
  permuteVertices(sqrtDet);
  permuteVertices(kind);
  permuteVertices(vertexChange);
  permuteVertices(vertexTet);
  for (int& t : vertexTet)
  {
    t = newTetId[t];
  }
  auto permuteTets = [&](auto& values)
  {
    std::remove_reference_t<decltype(values)> out(tetOrder.size());
    for (std::size_t i = 0; i < tetOrder.size(); ++i)
    {
      out[i] = values[tetOrder[i]];
    }
    values.swap(out);
  };
  permuteTets(tets);
  permuteTets(neighbours);
  permuteTets(faceTag);
  permuteTets(region);
  permuteTets(qualityCache);
  permuteTets(tetChange);
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      tets[t][i] = newVertexId[tets[t][i]];
      if (neighbours[t][i] >= 0)
      {
        neighbours[t][i] = newTetId[neighbours[t][i]];
      }
    }
  }
  tetStamp.assign(tets.size(), 0);
  vertexMark.assign(nv, 0);
  freeTets.clear();
}

} // namespace metricalign
