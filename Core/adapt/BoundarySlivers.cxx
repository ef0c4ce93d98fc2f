#include "adapt/BoundarySlivers.h"

#include "adapt/LocalReconnection.h"

#include "adapt/Predicates.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

bool isDomainBoundaryFace(const MutableTetMesh& mesh, int t, int i)
{
  return mesh.faceTag[t][i] >= 0 && mesh.neighbours[t][i] < 0;
}

/// The surface pair (a, b, r0), (a, rk, b) of patch `tag` may become (a, rk, r0), (rk, b, r0)
/// when the surface barely moves, by either measure (within maxDeviation of the edges):
///  - the tet (a, b, r0, rk) between both pairs is thin: the distance between its edges ab and
///    r0 rk, 6 |V| / |ab x r0rk|, is small (a sliver next to a ridge: the pair is nearly flat);
///  - the new edge's midpoint is as close to the input surface as the farthest edge midpoint
///    of the old pair (a strongly curved patch, where every chord is off the surface: the
///    flip keeps the local discretisation error);
/// and no new face turns away from the old pair's summed normal.
bool surfacePairSwappable(const AdaptContext& ctx, int a, int b, int r0, int rk, int tag, const BoundarySliverRules& rules)
{
  const MutableTetMesh& mesh = ctx.mesh;
  const Vec3& pa = mesh.points[a];
  const Vec3& pb = mesh.points[b];
  const Vec3& p0 = mesh.points[r0];
  const Vec3& pk = mesh.points[rk];
  const Vec3 eOld = pb - pa;
  const Vec3 eNew = pk - p0;
  const double cross = eOld.cross(eNew).norm();
  const double shorter = std::min(eOld.norm(), eNew.norm());
  if (!(cross > 0.0) || !(shorter > 0.0))
  {
    return false;
  }
  const double sixV = std::abs(eOld.dot((p0 - pa).cross(pk - pa)));
  if (!(sixV / cross <= rules.maxDeviation * shorter))
  {
    auto offSurface = [&](const Vec3& x, const Vec3& y) {
      const Vec3 m = 0.5 * (x + y);
      return (ctx.boundary.projectToSurface(m, tag) - m).norm();
    };
    const double dOld = std::max({ offSurface(pa, pb), offSurface(pa, p0), offSurface(pb, p0),
      offSurface(pa, pk), offSurface(pb, pk) });
    if (!(offSurface(p0, pk) <= std::max(dOld, rules.maxDeviation * eNew.norm())))
    {
      return false;
    }
  }
  // Area vectors of the old faces, both oriented along the quad a -> rk -> b -> r0.
  const Vec3 nOld = eOld.cross(p0 - pa) + (pk - pa).cross(pb - pa);
  const double cosMax = std::cos(rules.maxNormalTurnDeg * kPi / 180.0);
  for (const Vec3& n : { Vec3((pk - pa).cross(p0 - pa)), Vec3((pb - pk).cross(p0 - pk)) })
  {
    if (!(n.dot(nOld) > cosMax * n.norm() * nOld.norm()))
    {
      return false;
    }
  }
  return true;
}

/// True when (u, v) is an edge of a tagged face (for a peel: the new boundary edge (u, v) must
/// not be one already, else it would carry four boundary faces).
bool onTaggedFace(MutableTetMesh& mesh, int u, int v, std::vector<int>& ballU)
{
  mesh.ball(u, ballU);
  for (int t : ballU)
  {
    if (mesh.localIndex(t, v) < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int w = mesh.tets[t][i];
      if (w != u && w != v && mesh.faceTag[t][i] >= 0)
      {
        return true;
      }
    }
  }
  return false;
}

/// Open chain r0..rk around boundary edge (a, b), from one domain-boundary face (a, b, r0) to
/// the other (a, b, rk), through untagged faces only; every shell tet in one region. On
/// success `tag` is the faces' common tag and (a, b, r0, r1) is positive (a and b swapped if
/// needed).
bool boundaryChain(MutableTetMesh& mesh, int& a, int& b, const std::vector<int>& shell, std::vector<int>& ring, int& tag)
{
  ring.clear();
  int t = -1, r0 = -1;
  for (int s : shell)
  {
    if (mesh.region[s] != mesh.region[shell[0]])
    {
      return false;
    }
    for (int i = 0; i < 4 && t < 0; ++i)
    {
      const int w = mesh.tets[s][i];
      if (w != a && w != b && isDomainBoundaryFace(mesh, s, i))
      {
        t = s;
        tag = mesh.faceTag[s][i];
        // The face opposite w is (a, b, r0): r0 is the fourth vertex.
        for (int x : mesh.tets[s])
        {
          if (x != a && x != b && x != w)
          {
            r0 = x;
          }
        }
      }
    }
  }
  if (t < 0)
  {
    return false;
  }
  ring.push_back(r0);
  for (std::size_t step = 0; step <= shell.size(); ++step)
  {
    int next = -1;
    for (int x : mesh.tets[t])
    {
      if (x != a && x != b && x != ring.back())
      {
        next = x;
      }
    }
    ring.push_back(next);
    // Across the face (a, b, next), opposite the previous ring vertex.
    const int li = mesh.localIndex(t, ring[ring.size() - 2]);
    if (mesh.faceTag[t][li] >= 0)
    {
      if (!isDomainBoundaryFace(mesh, t, li) || mesh.faceTag[t][li] != tag)
      {
        return false;
      }
      break;
    }
    t = mesh.neighbours[t][li];
    if (t < 0)
    {
      return false;
    }
  }
  if (ring.size() != shell.size() + 1)
  {
    return false;
  }
  const auto& P = mesh.points;
  const int o = orient3dSign(P[a], P[b], P[ring[0]], P[ring[1]]);
  if (o == 0)
  {
    return false;
  }
  if (o < 0)
  {
    std::swap(a, b);
  }
  return true;
}

/// Faces (a, b, r0) and (a, rk, b) coplanar within 2 degrees: swapBoundaryEdge's case (left
/// to it: doing these here too changed the box benchmarks' outcome for the worse, cube-linear
/// standard min Q 0.60 -> 0.53). A degenerate face has no normal and is not coplanar.
bool coplanarPair(const MutableTetMesh& mesh, int a, int b, int r0, int rk)
{
  const Vec3& pa = mesh.points[a];
  const Vec3 n1 = (mesh.points[b] - pa).cross(mesh.points[r0] - pa).normalized();
  const Vec3 n2 = (mesh.points[rk] - pa).cross(mesh.points[b] - pa).normalized();
  return std::abs(n1.dot(n2)) >= 0.99939;
}

bool surfaceChangesAllowed(const AdaptContext& ctx)
{
  return ctx.options.surfaceFlips && !ctx.options.keepInputBoundary;
}
} // namespace

bool flipBoundaryEdge(AdaptContext& ctx, int a, int b, const BoundarySliverRules& rules)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (!surfaceChangesAllowed(ctx) || ctx.boundary.isRidgeEdge(a, b) || ctx.boundary.isNonManifoldEdge(a, b))
  {
    return false;
  }
  std::vector<int> shell, ring, existing;
  mesh.shell(a, b, shell);
  int tag = -1;
  if (shell.size() < 2 || shell.size() > 7 || !boundaryChain(mesh, a, b, shell, ring, tag))
  {
    return false;
  }
  const int r0 = ring.front(), rk = ring.back();
  if (coplanarPair(mesh, a, b, r0, rk) || !surfacePairSwappable(ctx, a, b, r0, rk, tag, rules))
  {
    return false;
  }
  mesh.shell(r0, rk, existing);
  if (!existing.empty())
  {
    return false; // the new boundary edge would duplicate an edge
  }
  return replaceOpenShell(ctx, a, b, shell, ring, tag, rules.minGain);
}

bool peelBoundaryTet(AdaptContext& ctx, int t, const BoundarySliverRules& rules)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (!surfaceChangesAllowed(ctx) || !mesh.alive(t))
  {
    return false;
  }
  const std::array<int, 4> v = mesh.tets[t];
  // Boundary faces opposite local vertices i and j share the edge of the two others.
  int bi = -1, bj = -1, count = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (mesh.faceTag[t][i] < 0)
    {
      continue;
    }
    if (!isDomainBoundaryFace(mesh, t, i))
    {
      return false;
    }
    ++count;
    (bi < 0 ? bi : bj) = i;
  }
  if (count != 2 || mesh.faceTag[t][bi] != mesh.faceTag[t][bj])
  {
    return false;
  }
  int a = -1, b = -1;
  for (int i = 0; i < 4; ++i)
  {
    if (i != bi && i != bj)
    {
      (a < 0 ? a : b) = v[i];
    }
  }
  const int r0 = v[bj], r1 = v[bi]; // apexes of the faces (a, b, r0) (opposite r1) and (a, b, r1)
  if (ctx.boundary.isRidgeEdge(a, b) || ctx.boundary.isNonManifoldEdge(a, b))
  {
    return false;
  }
  // The faces (a, r0, r1) and (b, r0, r1) become boundary: their outside tets are re-added so
  // that replace() tags those faces (it leaves only domain-boundary faces uncovered).
  const int na = mesh.neighbours[t][mesh.localIndex(t, b)];
  const int nb = mesh.neighbours[t][mesh.localIndex(t, a)];
  if (na < 0 || nb < 0 || mesh.region[na] != mesh.region[t] || mesh.region[nb] != mesh.region[t])
  {
    return false;
  }
  std::vector<int> scratch;
  if (onTaggedFace(mesh, r0, r1, scratch) || !surfacePairSwappable(ctx, a, b, r0, r1, mesh.faceTag[t][bi], rules))
  {
    return false;
  }
  const int tag = mesh.faceTag[t][bi];
  const std::array<int, 3> fa = sortedKey(a, r0, r1), fb = sortedKey(b, r0, r1);
  auto tagOf = [&](const std::array<int, 3>& key) { return key == fa || key == fb ? tag : -1; };
  const std::vector<NewTet> added{ { mesh.tets[na], mesh.region[na] }, { mesh.tets[nb], mesh.region[nb] } };
  if (!mesh.replace({ t, na, nb }, added, tagOf, true))
  {
    return false;
  }
  ++ctx.stats.swapped;
  return true;
}

std::size_t boundarySliverSweep(AdaptContext& ctx, double below, const BoundarySliverRules& rules)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (!surfaceChangesAllowed(ctx))
  {
    return 0;
  }
  struct Candidate
  {
    double q;
    int t;
    std::array<int, 4> v;
  };
  std::vector<Candidate> bad;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (!mesh.alive(t))
    {
      continue;
    }
    int onBoundary = 0;
    for (int v : mesh.tets[t])
    {
      onBoundary += mesh.kind[v] != VertexKind::Interior ? 1 : 0;
    }
    if (onBoundary >= 3)
    {
      const double q = ctx.tetQuality(t);
      if (q < below)
      {
        bad.push_back({ q, t, mesh.tets[t] });
      }
    }
  }
  std::sort(bad.begin(), bad.end(), [](const Candidate& x, const Candidate& y) { return x.q < y.q || (x.q == y.q && x.t < y.t); });
  std::size_t done = 0;
  for (const Candidate& c : bad)
  {
    ctx.poll();
    const int t = c.t;
    if (!mesh.alive(t) || mesh.tets[t] != c.v)
    {
      continue; // replaced (the slot may hold a new tet)
    }
    if (peelBoundaryTet(ctx, t, rules))
    {
      ++done;
      continue;
    }
    const std::array<int, 4> v = mesh.tets[t];
    for (int i = 0; i < 4; ++i)
    {
      bool flipped = false;
      for (int j = i + 1; j < 4 && !flipped; ++j)
      {
        flipped = mesh.kind[v[i]] != VertexKind::Interior && mesh.kind[v[j]] != VertexKind::Interior &&
          flipBoundaryEdge(ctx, v[i], v[j], rules);
      }
      if (flipped)
      {
        ++done;
        break;
      }
    }
  }
  return done;
}

} // namespace metricalign
