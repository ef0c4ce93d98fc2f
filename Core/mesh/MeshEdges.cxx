#include "mesh/MeshEdges.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace metricalign
{

namespace
{

void checkIndices(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints)
{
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

} // namespace

MeshEdges extractEdges(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints)
{
  checkIndices(tets, numTets, numPoints);
  if (numTets > 0x7fffffffu / 6 || numPoints > 0x7fffffffu)
  {
    throw std::invalid_argument("extractEdges: mesh too large for 32-bit edge slots");
  }
  const std::size_t numSlots = 6 * numTets;
  // Bucket every tet edge slot (t*6 + local) under its smaller vertex: a CSR adjacency.
  std::vector<std::uint32_t> start(numPoints + 1, 0);
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (const auto& lv : kTetEdgeVertices)
    {
      ++start[std::min(tets[t][lv[0]], tets[t][lv[1]]) + 1];
    }
  }
  for (std::size_t i = 0; i < numPoints; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<int> other(numSlots);
  std::vector<std::uint32_t> slotOf(numSlots);
  for (std::size_t t = 0; t < numTets; ++t)
  {
    for (int e = 0; e < 6; ++e)
    {
      const int a = tets[t][kTetEdgeVertices[e][0]];
      const int b = tets[t][kTetEdgeVertices[e][1]];
      const std::uint32_t pos = fill[std::min(a, b)]++;
      other[pos] = std::max(a, b);
      slotOf[pos] = static_cast<std::uint32_t>(6 * t + e);
    }
  }

  MeshEdges result;
  result.edges.reserve(numSlots / 4 + 16);
  result.tetEdges.resize(numTets);
  // Per lower vertex: its few distinct upper neighbours, sorted, numbered in that order.
  // `stamp`/`idOf` are indexed by the upper vertex and reset lazily through the stamp.
  std::vector<int> stamp(numPoints, -1);
  std::vector<int> idOf(numPoints, -1);
  std::vector<int> distinct;
  for (std::size_t a = 0; a < numPoints; ++a)
  {
    distinct.clear();
    for (std::uint32_t pos = start[a]; pos < start[a + 1]; ++pos)
    {
      const int b = other[pos];
      if (stamp[b] != static_cast<int>(a))
      {
        stamp[b] = static_cast<int>(a);
        distinct.push_back(b);
      }
    }
    std::sort(distinct.begin(), distinct.end());
    for (int b : distinct)
    {
      idOf[b] = static_cast<int>(result.edges.size());
      result.edges.push_back({ { static_cast<int>(a), b } });
    }
    for (std::uint32_t pos = start[a]; pos < start[a + 1]; ++pos)
    {
      const std::uint32_t slot = slotOf[pos];
      result.tetEdges[slot / 6][slot % 6] = idOf[other[pos]];
    }
  }
  return result;
}

} // namespace metricalign
