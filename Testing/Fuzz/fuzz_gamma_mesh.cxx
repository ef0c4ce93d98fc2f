// libFuzzer entry point for the Gamma mesh/solution readers. Any input must either fail with a
// message or parse into data that writes and reads back identically (ASCII and binary); a crash,
// an overread (under ASan) or an abort() here is a bug.
#include "io/GammaMesh.h"
#include "io/GammaSolution.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace
{
using namespace metricalign;

bool sameMesh(const GammaMesh& a, const GammaMesh& b)
{
  return a.vertices == b.vertices && a.vertexRefs == b.vertexRefs && a.tets == b.tets &&
    a.tetRefs == b.tetRefs && a.triangles == b.triangles && a.triangleRefs == b.triangleRefs &&
    a.edges == b.edges && a.edgeRefs == b.edgeRefs && a.corners == b.corners &&
    a.ridges == b.ridges;
}

bool sameValues(const std::vector<double>& a, const std::vector<double>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
    {
      return false;
    }
  }
  return true;
}

void checkMesh(const char* data, std::size_t size)
{
  GammaMesh mesh;
  std::string error;
  if (!parseGammaMesh(data, size, mesh, error))
  {
    if (error.empty())
    {
      std::abort();
    }
    return;
  }
  for (bool binary : { false, true })
  {
    std::string bytes;
    GammaMesh back;
    if (!formatGammaMesh(mesh, { binary, 2 }, bytes, error) ||
      !parseGammaMesh(bytes.data(), bytes.size(), back, error) || !sameMesh(mesh, back))
    {
      std::abort();
    }
  }
}

void checkSolution(const char* data, std::size_t size)
{
  GammaSolution solution;
  std::string error;
  if (!parseGammaSolution(data, size, solution, error))
  {
    if (error.empty())
    {
      std::abort();
    }
    return;
  }
  for (bool binary : { false, true })
  {
    std::string bytes;
    GammaSolution back;
    if (!formatGammaSolution(solution, { binary, 2 }, bytes, error) ||
      !parseGammaSolution(bytes.data(), bytes.size(), back, error) ||
      back.types != solution.types || back.numVertices != solution.numVertices ||
      !sameValues(back.values, solution.values))
    {
      std::abort();
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const char* bytes = reinterpret_cast<const char*>(data);
  checkMesh(bytes, size);
  checkSolution(bytes, size);
  return 0;
}
