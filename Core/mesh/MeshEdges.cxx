#include "mesh/MeshEdges.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace metricalign
{

namespace
{

/// Local edge id of the vertex pair (i, j), i != j.
constexpr int kEdgeOfPair[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };

void checkInput(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints)
{
  if (numTets > 0x3fffffffu || numPoints > 0x7fffffffu)
  {
    throw std::invalid_argument("extractEdges: mesh too large for 32-bit incidence ids");
  }
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (int v : tets[t])
    {
      if (v < 0 || static_cast<std::size_t>(v) >= numPoints)
      {
        throw std::invalid_argument("extractEdges: tet " + std::to_string(t) +
          " references vertex " + std::to_string(v) + " outside [0, " +
          std::to_string(numPoints) + ")");
      }
    }
  }
}

/// Vertex -> incident (tet * 4 + local index), in CSR form, tets in ascending order.
struct VertexTets
{
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> corner;
};

VertexTets vertexTets(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints)
{
  VertexTets vt;
  vt.start.assign(numPoints + 1, 0);
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (int v : tets[t])
    {
      ++vt.start[v + 1];
    }
  }
  for (std::size_t i = 0; i < numPoints; ++i)
  {
    vt.start[i + 1] += vt.start[i];
  }
  vt.corner.resize(4 * numTets);
  std::vector<std::uint32_t> fill(vt.start.begin(), vt.start.end() - 1);
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      vt.corner[fill[tets[t][i]]++] = static_cast<std::uint32_t>(4 * t + i);
    }
  }
  return vt;
}

} // namespace

MeshEdges extractEdges(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints)
{
  checkInput(tets, numTets, numPoints);
  const VertexTets vt = vertexTets(tets, numTets, numPoints);
  MeshEdges result;
  result.edges.reserve(numTets + numTets / 2 + 16);
  result.tetEdges.resize(numTets);
  // Each edge is owned by its smaller vertex a: collect a's distinct larger neighbours, number
  // them in ascending order (lexicographic edge order), then fill the owned tet edge slots.
  // `stamp`/`idOf` are indexed by the neighbour and reset lazily through the stamp.
  std::vector<int> stamp(numPoints, -1);
  std::vector<int> idOf(numPoints, -1);
  std::vector<int> distinct;
  for (std::size_t av = 0; av < numPoints; ++av)
  {
    const int a = static_cast<int>(av);
    distinct.clear();
    for (std::uint32_t pos = vt.start[av]; pos < vt.start[av + 1]; ++pos)
    {
      for (int b : tets[vt.corner[pos] / 4])
      {
        if (b > a && stamp[b] != a)
        {
          stamp[b] = a;
          distinct.push_back(b);
        }
      }
    }
    std::sort(distinct.begin(), distinct.end());
    for (int b : distinct)
    {
      idOf[b] = static_cast<int>(result.edges.size());
      result.edges.push_back({ { a, b } });
    }
    for (std::uint32_t pos = vt.start[av]; pos < vt.start[av + 1]; ++pos)
    {
      const std::uint32_t t = vt.corner[pos] / 4;
      const int i = static_cast<int>(vt.corner[pos] % 4);
      for (int j = 0; j < 4; ++j)
      {
        const int b = tets[t][j];
        if (b > a)
        {
          result.tetEdges[t][kEdgeOfPair[i][j]] = idOf[b];
        }
        else if (b == a && j != i)
        {
          // Repeated vertex: a degenerate edge (a, a), numbered once per vertex.
          if (stamp[a] != -2 - a)
          {
            stamp[a] = -2 - a;
            idOf[a] = static_cast<int>(result.edges.size());
            result.edges.push_back({ { a, a } });
          }
          result.tetEdges[t][kEdgeOfPair[i][j]] = idOf[a];
        }
      }
    }
  }
  return result;
}

} // namespace metricalign
