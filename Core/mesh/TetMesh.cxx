#include "mesh/TetMesh.h"

#include <algorithm>
#include <cstdint>

namespace metricalign
{

double signedVolume(const TetMesh& mesh, int t)
{
  const auto& v = mesh.tets[static_cast<std::size_t>(t)];
  return tetVolume(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
}

double totalVolume(const TetMesh& mesh)
{
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    sum += signedVolume(mesh, static_cast<int>(t));
  }
  return sum;
}

std::size_t countNonPositiveTets(const TetMesh& mesh)
{
  std::size_t count = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    count += signedVolume(mesh, static_cast<int>(t)) <= 0.0 ? 1 : 0;
  }
  return count;
}

namespace
{

/// One side of a face, filed in the bucket of its smallest vertex id.
struct FaceSide
{
  int mid;
  int high;
  int side; // 4 * tet + local face
};

/// Sorts the ids of a face; returns true when the sort was an odd permutation.
bool sortFace(std::array<int, 3>& f)
{
  bool odd = false;
  if (f[0] > f[1])
  {
    std::swap(f[0], f[1]);
    odd = !odd;
  }
  if (f[1] > f[2])
  {
    std::swap(f[1], f[2]);
    odd = !odd;
  }
  if (f[0] > f[1])
  {
    std::swap(f[0], f[1]);
    odd = !odd;
  }
  return odd;
}

bool sideParity(const TetMesh& mesh, int side)
{
  std::array<int, 3> f = tetFace(mesh.tets[static_cast<std::size_t>(side / 4)], side % 4);
  return sortFace(f);
}

} // namespace

std::vector<std::array<int, 4>> buildFaceAdjacency(const TetMesh& mesh)
{
  FaceAdjacencyStats stats;
  return buildFaceAdjacency(mesh, stats);
}

std::vector<std::array<int, 4>> buildFaceAdjacency(const TetMesh& mesh, FaceAdjacencyStats& stats)
{
  stats = FaceAdjacencyStats();
  const std::size_t numTets = mesh.tets.size();
  std::vector<std::array<int, 4>> neighbours(numTets, std::array<int, 4>{ { -1, -1, -1, -1 } });
  if (numTets == 0)
  {
    return neighbours;
  }
  int maxId = 0;
  for (const auto& tet : mesh.tets)
  {
    maxId = std::max({ maxId, tet[0], tet[1], tet[2], tet[3] });
  }
  // Counting sort of the 4n face sides on their smallest vertex: buckets are tiny (about
  // 24 sides per vertex in a typical mesh), so the per-bucket sort is nearly free.
  std::vector<std::int64_t> start(static_cast<std::size_t>(maxId) + 2, 0);
  for (const auto& tet : mesh.tets)
  {
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f = tetFace(tet, i);
      ++start[static_cast<std::size_t>(std::min({ f[0], f[1], f[2] })) + 1];
    }
  }
  for (std::size_t v = 1; v < start.size(); ++v)
  {
    start[v] += start[v - 1];
  }
  std::vector<FaceSide> sides(4 * numTets);
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f = tetFace(mesh.tets[t], i);
      sortFace(f);
      sides[static_cast<std::size_t>(fill[static_cast<std::size_t>(f[0])]++)] =
        FaceSide{ f[1], f[2], static_cast<int>(4 * t) + i };
    }
  }
  const auto less = [](const FaceSide& a, const FaceSide& b) {
    return a.mid != b.mid ? a.mid < b.mid : (a.high != b.high ? a.high < b.high : a.side < b.side);
  };
  for (std::size_t v = 0; v + 1 < start.size(); ++v)
  {
    const auto first = sides.begin() + start[v];
    const auto last = sides.begin() + start[v + 1];
    std::sort(first, last, less);
    for (auto group = first; group != last;)
    {
      auto end = group + 1;
      while (end != last && end->mid == group->mid && end->high == group->high)
      {
        ++end;
      }
      const auto count = end - group;
      if (count == 1)
      {
        ++stats.boundaryFaces;
      }
      else if (count == 2)
      {
        const int a = group->side;
        const int b = (group + 1)->side;
        neighbours[static_cast<std::size_t>(a / 4)][static_cast<std::size_t>(a % 4)] = b / 4;
        neighbours[static_cast<std::size_t>(b / 4)][static_cast<std::size_t>(b % 4)] = a / 4;
        ++stats.interiorFaces;
        if (sideParity(mesh, a) == sideParity(mesh, b))
        {
          ++stats.misorientedFaces;
        }
      }
      else
      {
        ++stats.nonManifoldFaces;
        for (auto s = group; s != end; ++s)
        {
          stats.nonManifoldSides.push_back({ { s->side / 4, s->side % 4 } });
        }
      }
      group = end;
    }
  }
  return neighbours;
}

} // namespace metricalign
