#include "mesh/BackgroundMesh.h"

#include "quality/HugePages.h"
#include "quality/Prefetch.h"
#include "quality/SymmetricSpectrum.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <future>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace metricalign
{

namespace
{

constexpr double kBaryTolerance = 1e-12;
// A step costs a few cache misses; past this the tree query is cheaper.
constexpr int kWalkStepCap = 32;

double minOf(const std::array<double, 4>& b)
{
  return std::min(std::min(b[0], b[1]), std::min(b[2], b[3]));
}

/// Closest point to p on triangle (a, b, c), as weights (wa, wb, wc) of the vertices
/// (Voronoi-region classification of p against the triangle's vertices and edges).
std::array<double, 3> closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return { { 1, 0, 0 } };
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return { { 0, 1, 0 } };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double t = d1 / (d1 - d3);
    return { { 1 - t, t, 0 } };
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return { { 0, 0, 1 } };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double t = d2 / (d2 - d6);
    return { { 1 - t, 0, t } };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { { 0, 1 - t, t } };
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0))
  {
    return { { 1, 0, 0 } }; // degenerate triangle
  }
  const double v = vb / denom;
  const double w = vc / denom;
  return { { 1 - v - w, v, w } };
}

/// The low 21 bits of x spread to every third bit (bit i -> bit 3i).
std::uint64_t spreadBits(std::uint64_t x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

} // namespace

BackgroundMesh::BackgroundMesh(TetMesh mesh, std::vector<Metric> pointMetrics)
  : mesh_(std::move(mesh))
  , metrics_(std::move(pointMetrics))
{
  if (metrics_.size() != mesh_.points.size())
  {
    throw std::invalid_argument("BackgroundMesh: one metric per point is required");
  }
  const int numPoints = static_cast<int>(mesh_.points.size());
  for (const auto& t : mesh_.tets)
  {
    for (int v : t)
    {
      if (v < 0 || v >= numPoints)
      {
        throw std::invalid_argument("BackgroundMesh: tet vertex id out of range");
      }
    }
  }
  for (const Vec3& p : mesh_.points)
  {
    bounds_.extend(p);
  }
  diagonal_ = mesh_.points.empty() ? 0.0 : bounds_.diagonal().norm();
  // The tet tree (about a third of the construction) reads only the points and tets: it is
  // built on a second thread while this one computes the rest (the same tree either way).
  std::future<BoxTree> tetTree;
  try
  {
    tetTree = std::async(std::launch::async, [this] { return BoxTree(tetBoxes()); });
  }
  catch (const std::system_error&)
  {
    tetTree = std::async(std::launch::deferred, [this] { return BoxTree(tetBoxes()); });
  }
  const std::vector<int> internalPoint = mortonPointOrder();
  resizeLarge(pointRecords_, metrics_.size());
  for (std::size_t i = 0; i < metrics_.size(); ++i)
  {
    pointRecords_[static_cast<std::size_t>(internalPoint[i])] = PointRecord{ logOf(metrics_[i]).m };
  }
  neighbours_ = buildFaceAdjacency(mesh_);
  resizeLarge(tetRecords_, mesh_.tets.size());
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
  {
    tetRecords_[t] = makeTetRecord(mesh_.tets[t], neighbours_[t], internalPoint);
  }
  resizeLarge(across_, mesh_.tets.size());
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
  {
    for (std::size_t f = 0; f < 4; ++f)
    {
      across_[t][f] = -1;
      const int n = neighbours_[t][f];
      for (int v : n >= 0 ? mesh_.tets[static_cast<std::size_t>(n)] : std::array<int, 4>{ { -1, -1, -1, -1 } })
      {
        const auto& own = mesh_.tets[t];
        if (v >= 0 && std::find(own.begin(), own.end(), v) == own.end())
        {
          across_[t][f] = internalPoint[static_cast<std::size_t>(v)];
        }
      }
    }
  }

  std::vector<Box3> boxes;
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (neighbours_[t][static_cast<std::size_t>(i)] < 0)
      {
        boundary_.push_back({ { static_cast<int>(t), i } });
        Box3 box;
        for (int v : tetFace(mesh_.tets[t], i))
        {
          box.extend(mesh_.points[static_cast<std::size_t>(v)]);
        }
        boxes.push_back(box);
      }
    }
  }
  boundaryTree_ = BoxTree(boxes);
  buildSeedGrid();
  tetTree_ = tetTree.get();
}

std::vector<Box3> BackgroundMesh::tetBoxes() const
{
  // Boxes slightly inflated so points on a face are inside the box of both of its tets.
  const Vec3 pad = Vec3::Constant(1e-10 * diagonal_);
  std::vector<Box3> boxes(mesh_.tets.size());
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
  {
    Box3 box;
    for (int v : mesh_.tets[t])
    {
      box.extend(mesh_.points[static_cast<std::size_t>(v)]);
    }
    boxes[t] = Box3(box.min() - pad, box.max() + pad);
  }
  return boxes;
}

std::vector<int> BackgroundMesh::mortonPointOrder() const
{
  // Quantise to 21 bits per axis over the bounding box; ties keep the input order.
  const std::size_t n = mesh_.points.size();
  std::vector<std::pair<std::uint64_t, int>> keys(n);
  const Vec3 extent = bounds_.diagonal();
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double x = extent[a] > 0 ? (mesh_.points[i][a] - bounds_.min()[a]) / extent[a] : 0.0;
      const double q = std::clamp(x, 0.0, 1.0) * 2097151.0;
      code |= spreadBits(static_cast<std::uint64_t>(q == q ? q : 0.0)) << a;
    }
    keys[i] = { code, static_cast<int>(i) };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> internal(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    internal[static_cast<std::size_t>(keys[k].second)] = static_cast<int>(k);
  }
  return internal;
}

void BackgroundMesh::buildSeedGrid()
{
  if (mesh_.tets.empty())
  {
    return;
  }
  // About 4 tets per grid cell, cells roughly cubic.
  const Vec3 extent = bounds_.diagonal().cwiseMax(Vec3::Constant(1e-12 * diagonal_ + 1e-300));
  const double targetCells = std::max(1.0, static_cast<double>(mesh_.tets.size()) / 4.0);
  const double cellSize = std::cbrt(extent.prod() / targetCells);
  for (int a = 0; a < 3; ++a)
  {
    const double n = std::ceil(extent[a] / std::max(cellSize, 1e-300));
    gridSize_[static_cast<std::size_t>(a)] = static_cast<int>(std::clamp(n, 1.0, 512.0));
    gridScale_[a] = gridSize_[static_cast<std::size_t>(a)] / extent[a];
  }
  gridCellDiagonal_ = gridScale_.cwiseInverse().norm();
  const std::size_t numCells = static_cast<std::size_t>(gridSize_[0]) *
    static_cast<std::size_t>(gridSize_[1]) * static_cast<std::size_t>(gridSize_[2]);
  seeds_.assign(numCells, -1);
  std::vector<double> best(numCells, std::numeric_limits<double>::infinity());
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t)
  {
    Vec3 c = Vec3::Zero();
    for (int v : mesh_.tets[t])
    {
      c += 0.25 * mesh_.points[static_cast<std::size_t>(v)];
    }
    std::size_t cell = 0;
    double d2 = 0;
    for (int a = 2; a >= 0; --a)
    {
      const double x = (c[a] - bounds_.min()[a]) * gridScale_[a];
      const int i = std::clamp(static_cast<int>(x), 0, gridSize_[static_cast<std::size_t>(a)] - 1);
      cell = cell * static_cast<std::size_t>(gridSize_[static_cast<std::size_t>(a)]) +
        static_cast<std::size_t>(i);
      const double off = (x - (i + 0.5)) / gridScale_[a];
      d2 += off * off;
    }
    if (d2 < best[cell])
    {
      best[cell] = d2;
      seeds_[cell] = static_cast<int>(t);
    }
  }
  fillEmptySeeds();
  seedRing_.assign(seeds_.size(), std::array<int, 8>{ { -1, -1, -1, -1, -1, -1, -1, -1 } });
  for (std::size_t cell = 0; cell < seeds_.size(); ++cell)
  {
    if (seeds_[cell] >= 0)
    {
      const TetRecord& seed = tetRecords_[static_cast<std::size_t>(seeds_[cell])];
      std::copy(seed.neighbours.begin(), seed.neighbours.end(), seedRing_[cell].begin());
      std::copy(seed.vertices.begin(), seed.vertices.end(), seedRing_[cell].begin() + 4);
    }
  }
}

void BackgroundMesh::fillEmptySeeds()
{
  // Empty cells (coarse tets, holes, outside a non-box domain) borrow a neighbour's seed,
  // sweeping until every cell has one: the walk then starts nearby instead of in the tree.
  const int nx = gridSize_[0];
  const int ny = gridSize_[1];
  const int nz = gridSize_[2];
  const auto index = [&](int i, int j, int k)
  {
    return static_cast<std::size_t>(i) +
      static_cast<std::size_t>(nx) *
      (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * static_cast<std::size_t>(k));
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> next(seeds_);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
          if (seeds_[index(i, j, k)] >= 0)
          {
            continue;
          }
          const std::array<std::array<int, 3>, 6> around{ { { { i - 1, j, k } },
            { { i + 1, j, k } }, { { i, j - 1, k } }, { { i, j + 1, k } }, { { i, j, k - 1 } },
            { { i, j, k + 1 } } } };
          for (const auto& c : around)
          {
            if (c[0] >= 0 && c[0] < nx && c[1] >= 0 && c[1] < ny && c[2] >= 0 && c[2] < nz &&
              seeds_[index(c[0], c[1], c[2])] >= 0)
            {
              next[index(i, j, k)] = seeds_[index(c[0], c[1], c[2])];
              changed = true;
              break;
            }
          }
        }
    seeds_.swap(next);
  }
}

int BackgroundMesh::seedTet(const Vec3& p, bool prefetchMetric) const
{
  if (seeds_.empty())
  {
    return -1;
  }
  const std::size_t cell = gridCell(p);
  const std::array<int, 8>& ring = seedRing_[cell];
  for (int i = 0; i < 4; ++i)
  {
    if (ring[static_cast<std::size_t>(i)] >= 0)
    {
      const TetRecord* record = &tetRecords_[static_cast<std::size_t>(ring[static_cast<std::size_t>(i)])];
      prefetchLine(record);
      prefetchLine(reinterpret_cast<const char*>(record) + 64);
    }
  }
  if (prefetchMetric)
  {
    for (int i = 4; i < 8; ++i)
    {
      if (ring[static_cast<std::size_t>(i)] >= 0)
      {
        prefetchLine(&pointRecords_[static_cast<std::size_t>(ring[static_cast<std::size_t>(i)])]);
      }
    }
  }
  return seeds_[cell];
}

std::size_t BackgroundMesh::gridCell(const Vec3& p) const
{
  std::size_t cell = 0;
  for (int a = 2; a >= 0; --a)
  {
    const double x = (p[a] - bounds_.min()[a]) * gridScale_[a];
    const int n = gridSize_[static_cast<std::size_t>(a)];
    const int i = x < 0 ? 0 : (x >= n ? n - 1 : static_cast<int>(x));
    cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
  }
  return cell;
}

BackgroundMesh::TetRecord BackgroundMesh::makeTetRecord(const std::array<int, 4>& tet,
  const std::array<int, 4>& neighbours, const std::vector<int>& internalPoint) const
{
  TetRecord record{};
  for (int i = 0; i < 4; ++i)
  {
    record.vertices[static_cast<std::size_t>(i)] =
      internalPoint[static_cast<std::size_t>(tet[static_cast<std::size_t>(i)])];
  }
  record.neighbours = neighbours;
  record.origin = mesh_.points[static_cast<std::size_t>(tet[0])];
  const Vec3& p0 = record.origin;
  const Vec3 e1 = mesh_.points[static_cast<std::size_t>(tet[1])] - p0;
  const Vec3 e2 = mesh_.points[static_cast<std::size_t>(tet[2])] - p0;
  const Vec3 e3 = mesh_.points[static_cast<std::size_t>(tet[3])] - p0;
  const Vec3 c23 = e2.cross(e3);
  const double volume = e1.dot(c23);
  if (std::abs(volume) > 0 && std::isfinite(volume))
  {
    const double inv = 1.0 / volume;
    record.rows = { c23 * inv, e3.cross(e1) * inv, e1.cross(e2) * inv };
  }
  else
  {
    record.rows[0][0] = std::numeric_limits<double>::quiet_NaN();
  }
  return record;
}

bool BackgroundMesh::barycentric(int t, const Vec3& p, std::array<double, 4>& bary) const
{
  const TetRecord& record = tetRecords_[static_cast<std::size_t>(t)];
  if (!record.valid())
  {
    return false;
  }
  const Vec3 q = p - record.origin;
  bary[1] = record.rows[0].dot(q);
  bary[2] = record.rows[1].dot(q);
  bary[3] = record.rows[2].dot(q);
  bary[0] = 1.0 - bary[1] - bary[2] - bary[3];
  return true;
}

int BackgroundMesh::walk(
  const Vec3& p, int start, std::array<double, 4>& bary, bool prefetchMetric) const
{
  int t = start;
  for (int step = 0; step < kWalkStepCap; ++step)
  {
    if (prefetchMetric)
    {
      // The metric needs the found tet's point records: ask for them as soon as the ids are
      // known (after a step, 3 are the previous tet's and the 4th comes from across_).
      prefetchLine(&across_[static_cast<std::size_t>(t)]);
      if (step == 0)
      {
        for (int v : tetRecords_[static_cast<std::size_t>(t)].vertices)
        {
          prefetchLine(&pointRecords_[static_cast<std::size_t>(v)]);
        }
      }
    }
    if (!barycentric(t, p, bary))
    {
      return -1;
    }
    // Leave through the face whose opposite vertex has the most negative weight.
    int exit = 0;
    for (int i = 1; i < 4; ++i)
    {
      exit = bary[static_cast<std::size_t>(i)] < bary[static_cast<std::size_t>(exit)] ? i : exit;
    }
    if (bary[static_cast<std::size_t>(exit)] >= -kBaryTolerance)
    {
      return t;
    }
    if (prefetchMetric)
    {
      const int v = across_[static_cast<std::size_t>(t)][static_cast<std::size_t>(exit)];
      prefetchLine(&pointRecords_[static_cast<std::size_t>(std::max(v, 0))]);
    }
    t = tetRecords_[static_cast<std::size_t>(t)].neighbours[static_cast<std::size_t>(exit)];
    if (t < 0)
    {
      return -1; // outside, or a non-convex domain: the tree decides
    }
  }
  return -1;
}

int BackgroundMesh::searchTree(const Vec3& p, std::array<double, 4>& bary) const
{
  int found = -1;
  double bestMin = -std::numeric_limits<double>::infinity();
  std::array<double, 4> b{};
  tetTree_.visitContaining(p,
    [&](int t)
    {
      if (!barycentric(t, p, b))
      {
        return true;
      }
      const double m = minOf(b);
      if (m > bestMin)
      {
        bestMin = m;
        found = t;
        bary = b;
      }
      return m < -kBaryTolerance;
    });
  return bestMin >= -kBaryTolerance ? found : -1;
}

PointLocation BackgroundMesh::nearestBoundary(const Vec3& p) const
{
  PointLocation loc;
  const auto faceVertices = [&](int face, std::array<Vec3, 3>& v)
  {
    const auto& side = boundary_[static_cast<std::size_t>(face)];
    const auto ids = tetFace(mesh_.tets[static_cast<std::size_t>(side[0])], side[1]);
    for (int k = 0; k < 3; ++k)
    {
      v[static_cast<std::size_t>(k)] =
        mesh_.points[static_cast<std::size_t>(ids[static_cast<std::size_t>(k)])];
    }
  };
  const auto [face, d2] = boundaryTree_.nearest(p,
    [&](int f)
    {
      std::array<Vec3, 3> v;
      faceVertices(f, v);
      const auto w = closestOnTriangle(p, v[0], v[1], v[2]);
      return (w[0] * v[0] + w[1] * v[1] + w[2] * v[2] - p).squaredNorm();
    });
  if (face < 0)
  {
    return loc;
  }
  std::array<Vec3, 3> v;
  faceVertices(face, v);
  const auto w = closestOnTriangle(p, v[0], v[1], v[2]);
  const auto& side = boundary_[static_cast<std::size_t>(face)];
  loc.tet = side[0];
  loc.bary = { { 0, 0, 0, 0 } };
  const auto& local = kTetFaceVertices[static_cast<std::size_t>(side[1])];
  for (int k = 0; k < 3; ++k)
  {
    loc.bary[static_cast<std::size_t>(local[static_cast<std::size_t>(k)])] =
      w[static_cast<std::size_t>(k)];
  }
  loc.distance = std::sqrt(d2);
  return loc;
}

PointLocation BackgroundMesh::locate(const Vec3& p, int* hint, double snapTolerance) const
{
  return locate(p, hint, snapTolerance, false);
}

PointLocation BackgroundMesh::locate(
  const Vec3& p, int* hint, double snapTolerance, bool prefetchMetric) const
{
  PointLocation loc;
  if (mesh_.tets.empty())
  {
    return loc;
  }
  const int numTets = static_cast<int>(mesh_.tets.size());
  int start = hint && *hint >= 0 && *hint < numTets ? *hint : -1;
  // A hint far from p (more than a few grid cells) would cost a long walk: use the grid.
  if (start < 0 ||
    (p - tetRecords_[static_cast<std::size_t>(start)].origin).squaredNorm() >
      4.0 * gridCellDiagonal_ * gridCellDiagonal_)
  {
    start = seedTet(p, prefetchMetric);
  }
  int t = start >= 0 ? walk(p, start, loc.bary, prefetchMetric) : -1;
  if (t < 0)
  {
    t = searchTree(p, loc.bary);
  }
  if (t >= 0)
  {
    loc.tet = t;
    loc.inside = true;
  }
  else
  {
    loc = nearestBoundary(p);
    const double tolerance = snapTolerance < 0 ? 1e-6 * diagonal_ : snapTolerance;
    loc.snapped = loc.tet >= 0 && loc.distance <= tolerance;
  }
  if (hint && loc.tet >= 0)
  {
    *hint = loc.tet;
  }
  return loc;
}

Metric BackgroundMesh::metricAt(const PointLocation& loc) const
{
  if (loc.tet < 0 || loc.tet >= static_cast<int>(mesh_.tets.size()))
  {
    return Metric();
  }
  const auto& tet = tetRecords_[static_cast<std::size_t>(loc.tet)].vertices;
  Metric sum(0, 0, 0, 0, 0, 0);
  for (int i = 0; i < 4; ++i)
  {
    const auto& l = pointRecords_[static_cast<std::size_t>(tet[static_cast<std::size_t>(i)])].log;
    const double w = loc.bary[static_cast<std::size_t>(i)];
    for (int k = 0; k < 6; ++k)
    {
      sum[k] += w * l[static_cast<std::size_t>(k)];
    }
  }
  return expOfLogTensor(sum);
}

Metric BackgroundMesh::expOfLogTensor(const Metric& logTensor)
{
  // exp by Newton interpolation on the eigenvalues (no eigenvectors): several times cheaper
  // than a decomposition, and immune to the repeated eigenvalues of typical metrics (two equal
  // sizes) that send the closed-form eigenvector solver to its iterative fallback. Its
  // absolute round-off grows with the eigenvalue spread, so very anisotropic tensors (size
  // ratio above 1e4, eigenvalue ratio above 1e8) take the decomposition instead.
  const ExpQuadraticForm form = expQuadraticForm(logTensor);
  const Vec3& mu = form.spectrum.mu;
  if (!(mu[0] - mu[2] < std::log(1e8)))
  {
    return expOf(logTensor);
  }
  Metric m = expOfShifted(form);
  const double scale = std::exp(form.spectrum.tau);
  for (int k = 0; k < 6; ++k)
  {
    m[k] *= scale;
  }
  return m;
}

Metric BackgroundMesh::evaluate(const Vec3& p, int* hint) const
{
  return metricAt(locate(p, hint, -1, true));
}

} // namespace metricalign
