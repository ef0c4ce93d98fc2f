#include "adapt/CavityInsertion.h"

#include "adapt/Predicates.h"

#include <algorithm>

namespace metricalign
{

int locatePoint(MutableTetMesh& mesh, const Vec3& p, int start)
{
  int t = start;
  if (t < 0 || t >= static_cast<int>(mesh.tets.size()) || !mesh.alive(t))
  {
    return -1;
  }
  // Visibility walk; the rotating first face breaks cycles in non-Delaunay meshes.
  const int maxSteps = 100000;
  for (int step = 0; step < maxSteps; ++step)
  {
    const auto& v = mesh.tets[t];
    int next = -2;
    const std::array<const Vec3*, 4> corners{ { &mesh.points[v[0]], &mesh.points[v[1]],
      &mesh.points[v[2]], &mesh.points[v[3]] } };
    for (int k = 0; k < 4; ++k)
    {
      const int i = (k + step) & 3;
      std::array<const Vec3*, 4> q = corners;
      q[i] = &p;
      if (orient3dSign(*q[0], *q[1], *q[2], *q[3]) < 0)
      {
        next = mesh.neighbours[t][i];
        break;
      }
    }
    if (next == -2)
    {
      return t;
    }
    if (next < 0)
    {
      return -1;
    }
    t = next;
  }
  return -1;
}

namespace
{
bool inMetricSphere(const AdaptContext& ctx, int t, const Vec3& p, double wp, const Mat3& M)
{
  const MutableTetMesh& mesh = ctx.mesh;
  const auto& v = mesh.tets[t];
  const Vec3& x0 = mesh.points[v[0]];
  const double w0 = ctx.weightOf(v[0]);
  Mat3 A;
  Vec3 rhs;
  for (int k = 1; k < 4; ++k)
  {
    const Vec3 u = mesh.points[v[k]] - x0;
    const Vec3 Mu = M * u;
    A.row(k - 1) = 2.0 * Mu.transpose();
    rhs[k - 1] = u.dot(Mu) - (ctx.weightOf(v[k]) - w0);
  }
  const double det = A.determinant();
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  const Vec3 c = A.inverse() * rhs; // c - x0
  const Vec3 d = (p - x0) - c;
  return d.dot(M * d) - wp < c.dot(M * c) - w0;
}

/// The metric tet t's circumsphere is measured in: the new point's, averaged half and half
/// with the tet's own (the mean of its vertices'), as in the anisotropic Delaunay kernel of
/// George and Borouchaki. With M(p) alone, where the metric changes across a cavity (a curved
/// 100:1 layer, or a layer interpolated from a coarse input), tets were kept or taken by a
/// metric that is not theirs, and the swaps had to redo the connection: polar-1 h0=0.001,
/// first pass through the CLI, 115k swaps and 42k changes in the first cycle (98k and 35k).
/// Lattice nodes keep M(p): their power cavities are sized by the lattice step, and with the
/// average the orthogonal meshes of 24 curved cases lost minimum quality (mean 0.313 -> 0.283;
/// an annulus in polar-1 0.400 -> 0.199) for +0.5% in band.
Mat3 cavityTestMetric(const MutableTetMesh& mesh, int t, const Mat3& pointMetric)
{
  Mat3 tetMetric = Mat3::Zero();
  for (int v : mesh.tets[t])
  {
    tetMetric += 0.25 * mesh.metrics[v].matrix();
  }
  return 0.5 * (pointMetric + tetMetric);
}
} // namespace

/// Shrink rounds that remove one offending tet each; later rounds remove all of them at once.
constexpr int kSingleShrinkRounds = 8;
/// The same for lattice nodes. Batch removal from the 8th round over-shrinks lattice cells
/// (cube-linear h0=0.001 orthogonal, analytic metric: orthogonality median 16.6 -> 19.8 deg);
/// one tet per round up to the 100-round limit took 28-65 s of placement through the CLI (the
/// metric interpolated from the 10^3 box). From the 30th round: 5 s, and the CLI's second and
/// third passes at 11.2 deg, 96.1% in band (one per round: 19.5 deg, 95.4%).
constexpr int kLatticeSingleShrinkRounds = 30;

InsertStatus insertPoint(AdaptContext& ctx, const Vec3& p, int start, double minDistance,
  int* newVertex, std::vector<int>* newTets, double weight)
{
  MutableTetMesh& mesh = ctx.mesh;
  const int t0 = locatePoint(mesh, p, start);
  if (t0 < 0)
  {
    return InsertStatus::Outside;
  }
  const Metric m = ctx.metricAt(p);
  // Cheap rejection on the containing tet and the far vertices of its neighbours first: most
  // too-close candidates are caught here, before their cavity is built.
  for (int i = 0; i < 4; ++i)
  {
    const int w = mesh.tets[t0][i];
    if (!ctx.transient(w) && ctx.distance(p, m, w) < minDistance)
    {
      return InsertStatus::TooClose;
    }
  }
  for (int i = 0; i < 4; ++i)
  {
    const int n = mesh.neighbours[t0][i];
    if (n < 0)
    {
      continue;
    }
    for (int j = 0; j < 4; ++j)
    {
      const int w = mesh.tets[n][j];
      if (mesh.neighbours[n][j] == t0 && !ctx.transient(w) && ctx.distance(p, m, w) < minDistance)
      {
        return InsertStatus::TooClose;
      }
    }
  }
  const Mat3 M = m.matrix();
  std::vector<int> cavity{ t0 };
  const unsigned s = mesh.nextStamp();
  mesh.tetStamp[t0] = s;
  const std::size_t maxCavity = 4000;
  for (std::size_t k = 0; k < cavity.size() && cavity.size() < maxCavity; ++k)
  {
    const int t = cavity[k];
    for (int i = 0; i < 4; ++i)
    {
      const int n = mesh.neighbours[t][i];
      if (n < 0 || mesh.faceTag[t][i] >= 0 || mesh.tetStamp[n] == s)
      {
        continue;
      }
      mesh.tetStamp[n] = s;
      if (inMetricSphere(ctx, n, p, weight, ctx.latticeCavities ? M : cavityTestMetric(mesh, n, M)))
      {
        cavity.push_back(n);
      }
    }
  }
  // Shrink until star-shaped and vertex-preserving: one offending tet per round for the first
  // rounds, then every offending tet of a round at once (the cavity kept connected to t0).
  // Cavities of thousands of flat tets (a coarse volume between a refined surface: cube-linear
  // from a 10^3 box through the CLI) took up to 100 rounds over the whole cavity each: 15-20 s
  // of placement instead of 3. Lattice nodes (AdaptContext::latticeCavities) wait longer.
  // A boundary face's soundness depends only on its tet and p, and the shrink rounds see the
  // same faces again and again: each is tested once per insertion.
  if (++ctx.faceSoundCall == 0)
  {
    std::fill(ctx.faceSoundStamp.begin(), ctx.faceSoundStamp.end(), 0u);
    ctx.faceSoundCall = 1;
  }
  ctx.faceSoundStamp.resize(mesh.tets.size(), 0u);
  ctx.faceSound.resize(mesh.tets.size());
  auto soundFace = [&](int t, int i)
  {
    if (ctx.faceSoundStamp[t] != ctx.faceSoundCall)
    {
      ctx.faceSoundStamp[t] = ctx.faceSoundCall;
      ctx.faceSound[t] = { { -1, -1, -1, -1 } };
    }
    signed char& known = ctx.faceSound[t][i];
    if (known < 0)
    {
      std::array<Vec3, 4> q{ { mesh.points[mesh.tets[t][0]], mesh.points[mesh.tets[t][1]],
        mesh.points[mesh.tets[t][2]], mesh.points[mesh.tets[t][3]] } };
      q[i] = p;
      known = isSoundTet(q[0], q[1], q[2], q[3]) ? 1 : 0;
    }
    return known == 1;
  };
  std::vector<int> faceVerts, offending;
  for (int round = 0; round < 100; ++round)
  {
    const unsigned cs = mesh.nextStamp();
    for (int t : cavity)
    {
      mesh.tetStamp[t] = cs;
    }
    faceVerts.clear();
    offending.clear();
    const bool batch =
      round >= (ctx.latticeCavities ? kLatticeSingleShrinkRounds : kSingleShrinkRounds);
    for (int t : cavity)
    {
      if (!batch && !offending.empty())
      {
        break;
      }
      for (int i = 0; i < 4; ++i)
      {
        const int n = mesh.neighbours[t][i];
        if (n >= 0 && mesh.tetStamp[n] == cs)
        {
          continue;
        }
        if (!soundFace(t, i))
        {
          offending.push_back(t);
          break;
        }
        for (int j = 0; j < 4; ++j)
        {
          if (j != i)
          {
            faceVerts.push_back(mesh.tets[t][j]);
          }
        }
      }
    }
    if (offending.empty())
    {
      // Every vertex of the cavity must remain on its boundary: one tet of each swallowed
      // vertex leaves the cavity (t0 only when it is the vertex's last one).
      std::sort(faceVerts.begin(), faceVerts.end());
      std::vector<int> swallowed;
      for (int t : cavity)
      {
        for (int w : mesh.tets[t])
        {
          if (!std::binary_search(faceVerts.begin(), faceVerts.end(), w))
          {
            swallowed.push_back(w);
          }
        }
      }
      std::sort(swallowed.begin(), swallowed.end());
      swallowed.erase(std::unique(swallowed.begin(), swallowed.end()), swallowed.end());
      for (int w : swallowed)
      {
        int pick = -1;
        for (int t : cavity)
        {
          if (mesh.localIndex(t, w) >= 0 && (pick < 0 || pick == t0))
          {
            pick = t;
          }
        }
        offending.push_back(pick);
        if (!batch)
        {
          break;
        }
      }
    }
    if (offending.empty())
    {
      break;
    }
    if (std::find(offending.begin(), offending.end(), t0) != offending.end())
    {
      return InsertStatus::Failed;
    }
    const unsigned os = mesh.nextStamp();
    for (int t : offending)
    {
      mesh.tetStamp[t] = os;
    }
    cavity.erase(
      std::remove_if(cavity.begin(), cavity.end(), [&](int t) { return mesh.tetStamp[t] == os; }),
      cavity.end());
    // Keep the cavity connected to t0.
    const unsigned rs = mesh.nextStamp();
    for (int t : cavity)
    {
      mesh.tetStamp[t] = rs;
    }
    const unsigned vs = mesh.nextStamp();
    std::vector<int> kept{ t0 };
    mesh.tetStamp[t0] = vs;
    for (std::size_t k = 0; k < kept.size(); ++k)
    {
      for (int i = 0; i < 4; ++i)
      {
        const int n = mesh.neighbours[kept[k]][i];
        if (n >= 0 && mesh.tetStamp[n] == rs && mesh.faceTag[kept[k]][i] < 0)
        {
          mesh.tetStamp[n] = vs;
          kept.push_back(n);
        }
      }
    }
    cavity.swap(kept);
    if (round == 99)
    {
      return InsertStatus::Failed;
    }
  }
  // Too close to any cavity vertex?
  const unsigned fs = mesh.nextStamp();
  for (int t : cavity)
  {
    mesh.tetStamp[t] = fs;
  }
  std::vector<NewTet> added;
  std::vector<int>& checked = ctx.scratchVertices;
  checked.clear();
  for (int t : cavity)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int n = mesh.neighbours[t][i];
      if (n >= 0 && mesh.tetStamp[n] == fs)
      {
        continue;
      }
      for (int j = 0; j < 4; ++j)
      {
        // Each cavity vertex lies on several boundary faces: measure it once.
        const int w = mesh.tets[t][j];
        if (j == i || std::find(checked.begin(), checked.end(), w) != checked.end())
        {
          continue;
        }
        checked.push_back(w);
        if (!ctx.transient(w) && ctx.distance(p, m, w) < minDistance)
        {
          return InsertStatus::TooClose;
        }
      }
      NewTet nt{ mesh.tets[t], mesh.region[t] };
      nt.v[i] = -2; // placeholder for the new vertex
      added.push_back(nt);
    }
  }
  const int pv = mesh.addVertex(p, m, VertexKind::Interior);
  if (weight != 0.0)
  {
    ctx.weight.resize(mesh.points.size(), 0.0);
    ctx.weight[pv] = weight;
  }
  for (NewTet& nt : added)
  {
    for (int& v : nt.v)
    {
      if (v == -2)
      {
        v = pv;
      }
    }
  }
  if (!mesh.replace(cavity, added))
  {
    if (static_cast<std::size_t>(pv) < ctx.weight.size())
    {
      ctx.weight.resize(pv);
    }
    mesh.popVertex();
    return InsertStatus::Failed;
  }
  if (newVertex)
  {
    *newVertex = pv;
  }
  if (newTets)
  {
    mesh.ball(pv, *newTets);
  }
  return InsertStatus::Inserted;
}

void countInsertStatus(AdaptStats& stats, InsertStatus s)
{
  if (s == InsertStatus::TooClose)
  {
    ++stats.rejectedTooClose;
  }
  else if (s != InsertStatus::Inserted)
  {
    ++stats.rejectedOutside;
  }
}

} // namespace metricalign
