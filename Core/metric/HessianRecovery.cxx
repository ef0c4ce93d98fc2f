#include "metric/HessianRecovery.h"

#include "mesh/MeshEdges.h"
#include "quality/ChunkedParallel.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

namespace metricalign
{

PointAdjacency buildPointAdjacency(const TetMesh& mesh)
{
  const MeshEdges edges = extractEdges(mesh.tets, mesh.points.size());
  PointAdjacency adj;
  adj.offsets.assign(mesh.points.size() + 1, 0);
  for (const auto& e : edges.edges)
  {
    if (e[0] != e[1])
    {
      ++adj.offsets[static_cast<std::size_t>(e[0]) + 1];
      ++adj.offsets[static_cast<std::size_t>(e[1]) + 1];
    }
  }
  for (std::size_t i = 1; i < adj.offsets.size(); ++i)
  {
    adj.offsets[i] += adj.offsets[i - 1];
  }
  adj.ids.resize(static_cast<std::size_t>(adj.offsets.back()));
  std::vector<int> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (const auto& e : edges.edges)
  {
    if (e[0] != e[1])
    {
      adj.ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(e[0])]++)] = e[1];
      adj.ids[static_cast<std::size_t>(fill[static_cast<std::size_t>(e[1])]++)] = e[0];
    }
  }
  for (std::size_t i = 0; i + 1 < adj.offsets.size(); ++i)
  {
    std::sort(adj.ids.begin() + adj.offsets[i], adj.ids.begin() + adj.offsets[i + 1]);
  }
  return adj;
}

namespace
{

using FitMatrix = Eigen::MatrixXd;

/// Grows `ring` (the points at graph distance 1..k of v, v excluded; `front` those at distance
/// k) by one ring. Membership is checked in the sorted copy `sorted`, so no array over all
/// points is needed and chunks of points can be processed in parallel.
void growRing(const PointAdjacency& adj, int v, std::vector<int>& ring, std::vector<int>& front,
  std::vector<int>& sorted, std::vector<int>& scratch)
{
  scratch.clear();
  if (ring.empty())
  {
    front.assign(1, v);
    sorted.assign(1, v);
  }
  for (int i : front)
  {
    for (int k = adj.offsets[static_cast<std::size_t>(i)];
         k < adj.offsets[static_cast<std::size_t>(i) + 1]; ++k)
    {
      scratch.push_back(adj.ids[static_cast<std::size_t>(k)]);
    }
  }
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  front.clear();
  for (int j : scratch)
  {
    if (!std::binary_search(sorted.begin(), sorted.end(), j))
    {
      front.push_back(j);
    }
  }
  ring.insert(ring.end(), front.begin(), front.end());
  const std::size_t old = sorted.size();
  sorted.insert(sorted.end(), front.begin(), front.end());
  std::inplace_merge(
    sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(old), sorted.end());
}

/// Weighted scaled quadratic fit at v over `ring`; false when rank-deficient or worse
/// conditioned than maxCondition.
bool fitPolynomial(const TetMesh& mesh, const double* values, int v, const std::vector<int>& ring,
  int degree, double maxCondition, FitMatrix& a, Eigen::VectorXd& b, SymmetricTensor& hessian)
{
  const Eigen::Index unknowns = degree >= 3 ? 19 : 9;
  if (static_cast<Eigen::Index>(ring.size()) < unknowns)
  {
    return false;
  }
  const Vec3& xv = mesh.points[static_cast<std::size_t>(v)];
  double s = 0.0;
  for (int j : ring)
  {
    s = std::max(s, (mesh.points[static_cast<std::size_t>(j)] - xv).squaredNorm());
  }
  s = std::sqrt(s);
  if (!(s > 0.0))
  {
    return false;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(ring.size());
  a.resize(m, unknowns);
  b.resize(m);
  const double fv = values[v];
  for (Eigen::Index r = 0; r < m; ++r)
  {
    const int j = ring[static_cast<std::size_t>(r)];
    const Vec3 u = (mesh.points[static_cast<std::size_t>(j)] - xv) / s;
    const double len = u.norm();
    // Coincident points carry no information about derivatives: weight 0.
    const double w = len > 1e-12 ? 1.0 / len : 0.0;
    a.row(r) << w * u.x(), w * u.y(), w * u.z(), 0.5 * w * u.x() * u.x(), 0.5 * w * u.y() * u.y(),
      0.5 * w * u.z() * u.z(), w * u.x() * u.y(), w * u.y() * u.z(), w * u.x() * u.z();
    if (unknowns == 19)
    {
      const double x = u.x(), y = u.y(), z = u.z();
      a.block<1, 10>(r, 9) << w * x * x * x, w * y * y * y, w * z * z * z, w * x * x * y,
        w * x * x * z, w * y * y * x, w * y * y * z, w * z * z * x, w * z * z * y, w * x * y * z;
    }
    b(r) = w * (values[j] - fv);
  }
  const Eigen::ColPivHouseholderQR<FitMatrix> qr(a);
  const auto& rd = qr.matrixQR().diagonal();
  const double largest = std::abs(rd(0));
  const double smallest = std::abs(rd(unknowns - 1));
  if (!(largest > 0.0) || !(smallest * maxCondition >= largest))
  {
    return false;
  }
  const Eigen::VectorXd c = qr.solve(b);
  const double scale = 1.0 / (s * s);
  // Unknown order: gradient (3), XX, YY, ZZ, XY, YZ, XZ: already the VTK tensor order.
  for (int k = 0; k < 6; ++k)
  {
    hessian[static_cast<std::size_t>(k)] = c(3 + k) * scale;
  }
  return true;
}

} // namespace

HessianRecoveryResult recoverHessians(const TetMesh& mesh, const double* values,
  const HessianRecoveryOptions& options, ProgressObserver* progress)
{
  HessianRecoveryResult result;
  const std::size_t n = mesh.points.size();
  auto fail = [&result](const std::string& message)
  {
    result.ok = false;
    result.message = message;
    result.hessians.clear();
    return result;
  };
  if (n < 4 || mesh.tets.empty())
  {
    return fail(
      "Hessian recovery needs a 3D mesh with at least 4 points and one tetrahedron (got " +
      std::to_string(n) + " points, " + std::to_string(mesh.tets.size()) + " tetrahedra)");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(values[i]))
    {
      std::ostringstream os;
      os << "point " << i << ": value is " << (std::isnan(values[i]) ? "NaN" : "infinite")
         << " (the field must be finite everywhere)";
      return fail(os.str());
    }
  }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    for (int id : mesh.tets[t])
    {
      if (id < 0 || static_cast<std::size_t>(id) >= n)
      {
        return fail("tetrahedron " + std::to_string(t) + " refers to point " + std::to_string(id) +
          " out of range");
      }
    }
  }

  const PointAdjacency adj = buildPointAdjacency(mesh);
  result.hessians.assign(n, SymmetricTensor{ { 0, 0, 0, 0, 0, 0 } });
  // Per-point outcome (per-item outputs keep the parallel loop deterministic).
  enum Outcome : char
  {
    kFailed = 0,
    kFirstRing,
    kGrown,
    kFallback,
    kIsolated
  };
  std::vector<char> outcome(n, kFailed);
  const int degree = options.degree >= 3 ? 3 : 2;
  const int unknowns = degree == 3 ? 19 : 9;
  const int minNeighbours =
    options.minNeighbours > 0 ? std::max(options.minNeighbours, unknowns) : (degree == 3 ? 30 : 12);
  const int maxRings = std::max(options.maxRings, 1);
  NullProgress none;
  const ChunkedStage stage{ progress ? *progress : static_cast<ProgressObserver&>(none), 0.0, 1.0,
    "Hessian recovery" };
  const int threads = options.threads > 0
    ? options.threads
    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  parallelChunks(n, 1024, threads, stage,
    [&](std::size_t first, std::size_t last)
    {
      std::vector<int> ring, front, sorted, scratch;
      FitMatrix a;
      Eigen::VectorXd b;
      for (std::size_t v = first; v < last; ++v)
      {
        const int vi = static_cast<int>(v);
        if (adj.offsets[v] == adj.offsets[v + 1])
        {
          outcome[v] = kIsolated;
          continue;
        }
        ring.clear();
        bool done = false;
        int rings = 1;
        for (; rings <= maxRings && !done; ++rings)
        {
          growRing(adj, vi, ring, front, sorted, scratch);
          const bool exhausted = front.empty();
          if (static_cast<int>(ring.size()) < minNeighbours && rings < maxRings && !exhausted)
          {
            continue;
          }
          done = fitPolynomial(
            mesh, values, vi, ring, degree, options.maxCondition, a, b, result.hessians[v]);
          if (done)
          {
            outcome[v] = rings > 1 ? kGrown : kFirstRing;
          }
          if (exhausted)
          {
            break; // the connected component is exhausted
          }
        }
        if (!done && degree == 3 &&
          fitPolynomial(mesh, values, vi, ring, 2, options.maxCondition, a, b, result.hessians[v]))
        {
          // Too few or too flat neighbours for a cubic: a quadratic may still be determined.
          outcome[v] = kFallback;
        }
      }
    });
  std::vector<char> recovered(n, 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    recovered[v] = outcome[v] != kFailed ? 1 : 0;
    result.isolatedPoints += outcome[v] == kIsolated ? 1 : 0;
    result.grownPoints += outcome[v] == kGrown ? 1 : 0;
    result.quadraticFallbackPoints += outcome[v] == kFallback ? 1 : 0;
  }

  // Degenerate points borrow the mean of their recovered neighbours.
  std::size_t fitted = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    fitted += recovered[v] && adj.offsets[v] != adj.offsets[v + 1] ? 1 : 0;
  }
  if (fitted == 0)
  {
    return fail("no point has a neighbourhood that determines a quadratic (at least 9 neighbours "
                "in general position are needed; the mesh has " +
      std::to_string(n) + " points)");
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    if (recovered[v])
    {
      continue;
    }
    ++result.degeneratePoints;
    SymmetricTensor sum{ { 0, 0, 0, 0, 0, 0 } };
    int count = 0;
    for (int k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k)
    {
      const auto j = static_cast<std::size_t>(adj.ids[static_cast<std::size_t>(k)]);
      if (recovered[j])
      {
        for (std::size_t c = 0; c < 6; ++c)
        {
          sum[c] += result.hessians[j][c];
        }
        ++count;
      }
    }
    for (std::size_t c = 0; c < 6; ++c)
    {
      result.hessians[v][c] = count > 0 ? sum[c] / count : 0.0;
    }
  }
  if (progress)
  {
    progress->progress(1.0, "Hessian recovery");
  }
  return result;
}

} // namespace metricalign
