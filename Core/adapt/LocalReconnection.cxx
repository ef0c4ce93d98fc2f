#include "adapt/LocalReconnection.h"

#include "adapt/EdgeSet.h"
#include "adapt/Predicates.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
/// Tets around edge (a, b): walked from startTet when given (>= 0, must contain the edge).
void shellOf(MutableTetMesh& mesh, int a, int b, int startTet, std::vector<int>& shell)
{
  if (startTet >= 0)
  {
    mesh.shellFrom(startTet, a, b, shell);
  }
  else
  {
    mesh.shell(a, b, shell);
  }
}

/// Ordered ring of the shell of (a, b) such that tets (a, b, c_i, c_{i+1}) are the stored
/// positive tets. Returns false for a boundary edge or an open shell.
bool orderedRing(
  MutableTetMesh& mesh, int a, int b, const std::vector<int>& shell, std::vector<int>& ring)
{
  ring.clear();
  if (shell.size() < 3)
  {
    return false;
  }
  const int region = mesh.region[shell[0]];
  for (int t : shell)
  {
    if (mesh.region[t] != region)
    {
      return false;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int v = mesh.tets[t][i];
      if (v != a && v != b && mesh.faceTag[t][i] >= 0)
      {
        return false; // a face containing ab is tagged
      }
    }
  }
  // In a positive tet (a, b, u, w) (even permutation), the next tet is across face opposite u.
  int t = shell[0];
  int u = -1, w = -1;
  {
    const auto& v = mesh.tets[t];
    std::array<int, 4> loc{};
    loc[0] = mesh.localIndex(t, a);
    loc[1] = mesh.localIndex(t, b);
    int k = 2;
    for (int i = 0; i < 4; ++i)
    {
      if (i != loc[0] && i != loc[1])
      {
        loc[k++] = i;
      }
    }
    // Parity of the permutation loc decides the order of the two others.
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (loc[i] > loc[j])
          ++inversions;
    u = v[loc[2]];
    w = v[loc[3]];
    if (inversions & 1)
    {
      std::swap(u, w);
    }
  }
  ring.push_back(u);
  ring.push_back(w);
  for (std::size_t step = 0; step < shell.size(); ++step)
  {
    // Move to the tet across the face (a, b, w) i.e. opposite u.
    const int n = mesh.neighbours[t][mesh.localIndex(t, u)];
    if (n < 0)
    {
      return false;
    }
    t = n;
    int x = -1;
    for (int i = 0; i < 4; ++i)
    {
      const int v = mesh.tets[t][i];
      if (v != a && v != b && v != w)
      {
        x = v;
      }
    }
    if (x == ring[0])
    {
      return ring.size() == shell.size();
    }
    u = w;
    w = x;
    ring.push_back(x);
    if (ring.size() > shell.size())
    {
      return false;
    }
  }
  return false;
}
} // namespace

bool bestRingTriangulation(AdaptContext& ctx, int a, int b, const std::vector<int>& ring,
  int region, double oldMin, double minGain, std::vector<NewTet>& added)
{
  const int n = static_cast<int>(ring.size());
  if (n < 3 || n > 8)
  {
    return false;
  }
  // Only triangulations whose every tet beats `floor` can be accepted, so sub-polygons and
  // triangles at or below it need no exact value: they are pruned (the accepted result is the
  // same). The programme runs on Q^3, which orders tets like Q without a cube root.
  const double floor = std::max(0.0, oldMin * (1.0 + minGain));
  const double floor3 = floor * floor * floor;
  auto triQ = [&](int i, int k, int j)
  {
    const double qa = ctx.qualityCubed({ { a, ring[i], ring[k], ring[j] } });
    if (qa <= floor3)
    {
      return qa; // cannot help: skip the second evaluation
    }
    const double qb = ctx.qualityCubed({ { b, ring[i], ring[j], ring[k] } });
    return std::min(qa, qb);
  };
  double best[8][8];
  int split[8][8];
  for (int len = 1; len < n; ++len)
  {
    for (int i = 0; i + len < n; ++i)
    {
      const int j = i + len;
      split[i][j] = -1;
      if (len == 1)
      {
        best[i][j] = 1e300;
        continue;
      }
      best[i][j] = -1.0;
      for (int k = i + 1; k < j; ++k)
      {
        const double sub = std::min(best[i][k], best[k][j]);
        if (sub <= std::max(best[i][j], floor3))
        {
          continue; // cannot beat the best split so far nor the floor
        }
        const double q = std::min(sub, triQ(i, k, j));
        if (q > best[i][j])
        {
          best[i][j] = q;
          split[i][j] = k;
        }
      }
    }
  }
  const double newMin3 = best[0][n - 1];
  if (!(newMin3 > floor3) || newMin3 <= 0.0 || split[0][n - 1] < 0)
  {
    return false;
  }
  added.clear();
  std::vector<std::array<int, 2>> stack{ { { 0, n - 1 } } };
  while (!stack.empty())
  {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2)
    {
      continue;
    }
    const int k = split[i][j];
    added.push_back({ { { a, ring[i], ring[k], ring[j] } }, region });
    added.push_back({ { { b, ring[i], ring[j], ring[k] } }, region });
    stack.push_back({ { i, k } });
    stack.push_back({ { k, j } });
  }
  return true;
}

namespace
{
/// The quality a reconnection of `shell` must beat: `floorQuality` when it is >= 0 (a last
/// resort), else the shell's own worst tet.
double floorOrWorst(AdaptContext& ctx, const std::vector<int>& shell, double floorQuality)
{
  if (floorQuality >= 0.0)
  {
    return floorQuality;
  }
  double worst = 1e300;
  for (int t : shell)
  {
    worst = std::min(worst, ctx.tetQuality(t));
  }
  return worst;
}

/// The edges of `added` that no tet of `removed` had (each once).
std::vector<std::array<int, 2>> newEdgesOf(
  const MutableTetMesh& mesh, const std::vector<int>& removed, const std::vector<NewTet>& added)
{
  std::vector<std::uint64_t> old, seen;
  for (int t : removed)
  {
    const auto& v = mesh.tets[t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        old.push_back(edgeKey(v[i], v[j]));
      }
    }
  }
  std::sort(old.begin(), old.end());
  std::vector<std::array<int, 2>> out;
  for (const NewTet& nt : added)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const std::uint64_t k = edgeKey(nt.v[i], nt.v[j]);
        if (!std::binary_search(old.begin(), old.end(), k) &&
          std::find(seen.begin(), seen.end(), k) == seen.end())
        {
          seen.push_back(k);
          out.push_back({ { nt.v[i], nt.v[j] } });
        }
      }
    }
  }
  return out;
}

/// True when every edge of `added` that no tet of `removed` had is within the limits.
bool newEdgesAllowed(AdaptContext& ctx, const std::vector<int>& removed,
  const std::vector<NewTet>& added, const EdgeLengthLimits& limits)
{
  if (!limits.active())
  {
    return true;
  }
  for (const auto& [x, y] : newEdgesOf(ctx.mesh, removed, added))
  {
    if (!limits.allows(ctx.edgeLength(x, y)))
    {
      return false;
    }
  }
  return true;
}

/// True when an edge of `added` that no tet of `removed` had is already in the mesh: the swap
/// would duplicate it, and a face could end up shared by 3 tets. In an embedding without folds
/// it cannot happen; on a sphere in a box (Testing/Python/test_mesher_curved_hole.py) 14 swaps
/// of a run would have done it, each with a new edge between two points of the curved wall.
/// Only such edges are looked up: every new edge cost a few % of a first pass.
bool newEdgeExists(
  MutableTetMesh& mesh, const std::vector<int>& removed, const std::vector<NewTet>& added)
{
  std::vector<int> tets;
  for (const auto& [x, y] : newEdgesOf(mesh, removed, added))
  {
    if (mesh.kind[x] == VertexKind::Interior || mesh.kind[y] == VertexKind::Interior)
    {
      continue;
    }
    mesh.shell(x, y, tets);
    if (!tets.empty())
    {
      return true;
    }
  }
  return false;
}

/// The edge swap of (a, b) over `shell`; its new tets must beat `floorQuality` * (1 + minGain),
/// or, with a negative floor, the shell's own worst tet by that gain.
bool swapEdgeShell(AdaptContext& ctx, int a, int b, double minGain, const std::vector<int>& shell,
  const EdgeLengthLimits& limits = EdgeLengthLimits{}, double floorQuality = -1.0)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> ring;
  if (shell.size() < 3 || shell.size() > 7 || !orderedRing(mesh, a, b, shell, ring))
  {
    return false;
  }
  const double oldMin = floorOrWorst(ctx, shell, floorQuality);
  std::vector<NewTet> added;
  if (!bestRingTriangulation(ctx, a, b, ring, mesh.region[shell[0]], oldMin, minGain, added) ||
    !newEdgesAllowed(ctx, shell, added, limits) || newEdgeExists(mesh, shell, added))
  {
    return false;
  }
  if (!mesh.replace(shell, added))
  {
    return false;
  }
  ++ctx.stats.swapped;
  return true;
}
} // namespace

bool swapEdge(
  AdaptContext& ctx, int a, int b, double minGain, int startTet, const EdgeLengthLimits& limits)
{
  std::vector<int> shell;
  shellOf(ctx.mesh, a, b, startTet, shell);
  return swapEdgeShell(ctx, a, b, minGain, shell, limits);
}

bool swapFace(AdaptContext& ctx, int t, int i, double minGain, const EdgeLengthLimits& limits)
{
  MutableTetMesh& mesh = ctx.mesh;
  const int n = mesh.neighbours[t][i];
  if (n < 0 || mesh.faceTag[t][i] >= 0 || mesh.region[n] != mesh.region[t])
  {
    return false;
  }
  const int d = mesh.tets[t][i];
  int e = -1;
  for (int j = 0; j < 4; ++j)
  {
    if (mesh.neighbours[n][j] == t)
    {
      e = mesh.tets[n][j];
    }
  }
  if (e < 0)
  {
    return false;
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
  const double floor =
    std::max(0.0, std::min(ctx.tetQuality(t), ctx.tetQuality(n)) * (1.0 + minGain));
  const double floor3 = floor * floor * floor; // compared on Q^3: no cube roots
  // Orient the ring so that (d, e, r0, r1) is positive if the configuration is valid.
  std::array<int, 3> r = f;
  const auto& P = mesh.points;
  if (orient3dSign(P[d], P[e], P[r[0]], P[r[1]]) <= 0)
  {
    std::swap(r[1], r[2]);
  }
  std::vector<NewTet> added;
  for (int j = 0; j < 3; ++j)
  {
    NewTet nt{ { { d, e, r[j], r[(j + 1) % 3] } }, mesh.region[t] };
    if (!(ctx.qualityCubed(nt.v) > floor3))
    {
      return false; // the worst new tet must beat the old worst
    }
    added.push_back(nt);
  }
  if (limits.active() && !limits.allows(ctx.edgeLength(d, e)))
  {
    return false;
  }
  // The new edge (d, e) must not exist already (else the swap would duplicate it).
  std::vector<int> tmp;
  mesh.shell(d, e, tmp);
  if (!tmp.empty())
  {
    return false;
  }
  if (!mesh.replace({ t, n }, added))
  {
    return false;
  }
  ++ctx.stats.swapped;
  return true;
}

namespace
{
bool swapBoundaryEdgeShell(AdaptContext& ctx, int a, int b, double minGain,
  const std::vector<int>& shell, const EdgeLengthLimits& limits = EdgeLengthLimits{},
  double floorQuality = -1.0)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (ctx.options.keepInputBoundary || ctx.boundary.isRidgeEdge(a, b) ||
    ctx.boundary.isNonManifoldEdge(a, b))
  {
    return false;
  }
  if (shell.size() < 2 || shell.size() > 7)
  {
    return false;
  }
  // The two boundary faces (a, b, x): exactly two, on the domain boundary, one tag.
  int t0 = -1, tag = -1, tagged = 0;
  for (int t : shell)
  {
    if (mesh.region[t] != mesh.region[shell[0]])
    {
      return false;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int v = mesh.tets[t][i];
      if (v == a || v == b || mesh.faceTag[t][i] < 0)
      {
        continue;
      }
      if (mesh.neighbours[t][i] >= 0 || (tag >= 0 && mesh.faceTag[t][i] != tag))
      {
        return false;
      }
      tag = mesh.faceTag[t][i];
      ++tagged;
      if (t0 < 0)
      {
        t0 = t;
      }
    }
  }
  if (tagged != 2 || t0 < 0)
  {
    return false;
  }
  // Chain r0..rk from one boundary face to the other around ab.
  std::vector<int> ring;
  {
    int u = -1, w = -1;
    for (int i = 0; i < 4; ++i)
    {
      const int v = mesh.tets[t0][i];
      if (v != a && v != b)
      {
        if (mesh.faceTag[t0][i] >= 0)
        {
          w = v; // face opposite w is the boundary face (a, b, u)
        }
        else
        {
          u = v;
        }
      }
    }
    if (u < 0 || w < 0)
    {
      return false; // t0 has both faces on the boundary: a cap, leave it
    }
    ring.push_back(u);
    ring.push_back(w);
    int t = t0;
    for (std::size_t step = 0; step < shell.size(); ++step)
    {
      const int lu = mesh.localIndex(t, ring[ring.size() - 2]);
      if (mesh.faceTag[t][lu] >= 0)
      {
        break; // reached the second boundary face
      }
      const int n = mesh.neighbours[t][lu];
      if (n < 0)
      {
        return false;
      }
      t = n;
      int x = -1;
      for (int v : mesh.tets[t])
      {
        if (v != a && v != b && v != ring.back())
        {
          x = v;
        }
      }
      ring.push_back(x);
    }
    if (ring.size() != shell.size() + 1)
    {
      return false;
    }
    // Orientation: (a, b, r0, r1) must be positive.
    std::array<int, 4> probe{ { a, b, ring[0], ring[1] } };
    if (ctx.quality(probe) <= 0.0)
    {
      std::reverse(ring.begin(), ring.end());
    }
  }
  const int r0 = ring.front(), rk = ring.back();
  // Keep the geometry: both boundary faces (nearly) coplanar.
  const Vec3 n1 =
    (mesh.points[b] - mesh.points[a]).cross(mesh.points[r0] - mesh.points[a]).normalized();
  const Vec3 n2 =
    (mesh.points[rk] - mesh.points[a]).cross(mesh.points[b] - mesh.points[a]).normalized();
  if (std::abs(n1.dot(n2)) < 0.99939) // 2 degrees
  {
    return false;
  }
  std::vector<int> existing;
  mesh.shell(r0, rk, existing);
  if (!existing.empty())
  {
    return false;
  }
  return replaceOpenShell(ctx, a, b, shell, ring, tag, minGain, limits, floorQuality);
}
} // namespace

bool replaceOpenShell(AdaptContext& ctx, int a, int b, const std::vector<int>& shell,
  const std::vector<int>& ring, int tag, double minGain, const EdgeLengthLimits& limits,
  double floorQuality)
{
  MutableTetMesh& mesh = ctx.mesh;
  const double oldMin = floorOrWorst(ctx, shell, floorQuality);
  std::vector<NewTet> added;
  if (!bestRingTriangulation(ctx, a, b, ring, mesh.region[shell[0]], oldMin, minGain, added) ||
    !newEdgesAllowed(ctx, shell, added, limits) || newEdgeExists(mesh, shell, added))
  {
    return false;
  }
  const int r0 = ring.front(), rk = ring.back();
  const std::array<int, 3> fa = sortedKey(a, r0, rk), fb = sortedKey(b, r0, rk);
  auto tagOf = [&](const std::array<int, 3>& key) { return key == fa || key == fb ? tag : -1; };
  if (!mesh.replace(shell, added, tagOf, true))
  {
    return false;
  }
  ++ctx.stats.swapped;
  return true;
}

bool removeEdgeBySwap(
  AdaptContext& ctx, int a, int b, double floorQuality, const EdgeLengthLimits& limits)
{
  std::vector<int> shell;
  shellOf(ctx.mesh, a, b, -1, shell);
  const bool onBoundary =
    ctx.mesh.kind[a] != VertexKind::Interior && ctx.mesh.kind[b] != VertexKind::Interior;
  return swapEdgeShell(ctx, a, b, 0.0, shell, limits, floorQuality) ||
    (ctx.options.surfaceFlips && onBoundary &&
      swapBoundaryEdgeShell(ctx, a, b, 0.0, shell, limits, floorQuality));
}

bool swapBoundaryEdge(AdaptContext& ctx, int a, int b, double minGain, int startTet)
{
  std::vector<int> shell;
  shellOf(ctx.mesh, a, b, startTet, shell);
  return swapBoundaryEdgeShell(ctx, a, b, minGain, shell);
}

std::size_t reconnectionSweep(
  AdaptContext& ctx, double threshold, double minGain, const EdgeLengthLimits& limits)
{
  MutableTetMesh& mesh = ctx.mesh;
  // A tet none of whose vertices changed since the previous sweep has the same shells and
  // face neighbours as then: its swaps would fail again.
  const std::uint64_t since = ctx.sweeps.reconnection;
  ctx.sweeps.reconnection = mesh.changeClock;
  std::vector<std::pair<double, int>> bad;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (mesh.alive(t) && mesh.tetVerticesChangedSince(t, since))
    {
      const double q = ctx.tetQuality(t);
      if (q < threshold)
      {
        bad.push_back({ q, t });
      }
    }
  }
  std::sort(bad.begin(), bad.end());
  std::size_t count = 0;
  std::vector<int> shell;
  auto anyChanged = [&](const std::vector<int>& tetIds)
  {
    for (int s : tetIds)
    {
      if (mesh.tetChangedSince(s, since))
      {
        return true;
      }
    }
    return false;
  };
  EdgeSet tried; // membership only: order-independent
  tried.reset(bad.size() * 3);
  for (const auto& [q0, t] : bad)
  {
    ctx.poll();
    if (!mesh.alive(t))
    {
      continue;
    }
    const std::array<int, 4> v = mesh.tets[t];
    (void)q0;
    bool done = false;
    for (int e = 0; e < 6 && !done; ++e)
    {
      static constexpr int ea[6] = { 0, 0, 0, 1, 1, 2 };
      static constexpr int eb[6] = { 1, 2, 3, 2, 3, 3 };
      const int va = v[ea[e]], vb = v[eb[e]];
      if (!mesh.changedSince(va, since) && !mesh.changedSince(vb, since))
      {
        continue;
      }
      if (tried.insert(edgeKey(va, vb)))
      {
        if (!mesh.changedSince(va, since) || !mesh.changedSince(vb, since))
        {
          continue; // a changed shell tet would have changed both ends: no walk needed
        }
        mesh.shellFrom(t, va, vb, shell);
        if (!anyChanged(shell))
        {
          continue; // same shell, same qualities as in the previous sweep: would fail again
        }
        const bool onBoundary =
          mesh.kind[va] != VertexKind::Interior && mesh.kind[vb] != VertexKind::Interior;
        done = swapEdgeShell(ctx, va, vb, minGain, shell, limits) ||
          (ctx.options.surfaceFlips && onBoundary &&
            swapBoundaryEdgeShell(ctx, va, vb, minGain, shell, limits));
      }
    }
    for (int i = 0; i < 4 && !done; ++i)
    {
      const int n = mesh.neighbours[t][i];
      if (mesh.alive(t) && mesh.tets[t] == v && n >= 0 &&
        (mesh.tetChangedSince(t, since) || mesh.tetChangedSince(n, since)))
      {
        done = swapFace(ctx, t, i, minGain, limits);
      }
    }
    count += done ? 1 : 0;
  }
  return count;
}

} // namespace metricalign
