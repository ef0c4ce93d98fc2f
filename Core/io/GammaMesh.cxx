#include "io/GammaMesh.h"

#include "io/GammaInput.h"
#include "io/GammaKeywords.h"
#include "io/GammaOutput.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

namespace metricalign
{
namespace
{
using gammaio::GammaFormatError;
using gammaio::GammaInput;
using gammaio::GammaOutput;

int readRef(GammaInput& in)
{
  const std::int64_t ref = in.readInt();
  if (ref < std::numeric_limits<int>::min() || ref > std::numeric_limits<int>::max())
  {
    in.fail("reference " + std::to_string(ref) + " does not fit 32 bits");
  }
  return static_cast<int>(ref);
}

/// A 1-based id in [1, 2^31-1] stored 0-based; the upper bound is checked once all is read.
int readId(GammaInput& in, const char* what, std::size_t entity)
{
  const std::int64_t id = in.readInt();
  if (id < 1 || id > std::numeric_limits<int>::max())
  {
    in.fail(std::string(what) + " " + std::to_string(id) + " of entry " +
      std::to_string(entity + 1) + " is not a valid 1-based id");
  }
  return static_cast<int>(id - 1);
}

void readVertices(GammaInput& in, GammaMesh& mesh)
{
  const std::size_t n = in.readCount(1, 3);
  mesh.vertices.resize(n);
  mesh.vertexRefs.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double x = in.readReal();
      if (!std::isfinite(x))
      {
        in.fail("coordinate of vertex " + std::to_string(i + 1) + " is not finite");
      }
      mesh.vertices[i][k] = x;
    }
    mesh.vertexRefs[i] = readRef(in);
  }
}

template <std::size_t N>
void readElements(GammaInput& in, std::vector<std::array<int, N>>& cells, std::vector<int>& refs)
{
  const std::size_t n = in.readCount(N + 1, 0);
  cells.resize(n);
  refs.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = 0; k < N; ++k)
    {
      cells[i][k] = readId(in, "vertex index", i);
    }
    refs[i] = readRef(in);
  }
}

void readIds(GammaInput& in, std::vector<int>& ids, const char* what)
{
  const std::size_t n = in.readCount(1, 0);
  ids.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    ids[i] = readId(in, what, i);
  }
}

void parse(GammaInput& in, GammaMesh& mesh, GammaFileInfo* info)
{
  in.readHeader();
  bool haveDimension = false;
  std::set<int> seen;
  while (in.nextKeyword())
  {
    const int code = in.code();
    const bool handled = code == gammaio::kDimension || code == gammaio::kVertices ||
      code == gammaio::kTetrahedra || code == gammaio::kTriangles || code == gammaio::kEdges ||
      code == gammaio::kCorners || code == gammaio::kRidges;
    if (!handled)
    {
      if (info)
      {
        info->skippedKeywords.push_back(in.name());
      }
      in.skipKeyword();
      continue;
    }
    if (!seen.insert(code).second)
    {
      in.fail("the keyword appears twice");
    }
    if (code != gammaio::kDimension && !haveDimension)
    {
      in.fail("found before Dimension");
    }
    switch (code)
    {
      case gammaio::kDimension:
      {
        const int dimension = in.readDimensionValue();
        if (dimension != 3)
        {
          in.fail("dimension " + std::to_string(dimension) + " is not supported (3D meshes only)");
        }
        haveDimension = true;
        break;
      }
      case gammaio::kVertices:
        readVertices(in, mesh);
        break;
      case gammaio::kTetrahedra:
        readElements<4>(in, mesh.tets, mesh.tetRefs);
        break;
      case gammaio::kTriangles:
        readElements<3>(in, mesh.triangles, mesh.triangleRefs);
        break;
      case gammaio::kEdges:
        readElements<2>(in, mesh.edges, mesh.edgeRefs);
        break;
      case gammaio::kCorners:
        readIds(in, mesh.corners, "vertex index");
        break;
      default:
        readIds(in, mesh.ridges, "edge index");
        break;
    }
    in.finishKeyword();
  }
  if (!haveDimension)
  {
    throw GammaFormatError("Dimension: missing");
  }
  if (info)
  {
    info->binary = in.binary();
    info->version = in.version();
  }
}

template <std::size_t N>
bool checkIds(const std::vector<std::array<int, N>>& cells, const std::vector<int>& refs,
  std::size_t vertexCount, const char* keyword, const char* entity, std::string& error)
{
  if (!refs.empty() && refs.size() != cells.size())
  {
    error = std::string(keyword) + ": " + std::to_string(refs.size()) + " refs for " +
      std::to_string(cells.size()) + " entries";
    return false;
  }
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    for (int id : cells[i])
    {
      if (id < 0 || static_cast<std::size_t>(id) >= vertexCount)
      {
        error = std::string(keyword) + ": vertex index " + std::to_string(std::int64_t(id) + 1) +
          " of " + entity + " " + std::to_string(i + 1) + " is out of range 1.." +
          std::to_string(vertexCount);
        return false;
      }
    }
  }
  return true;
}

bool checkList(const std::vector<int>& ids, std::size_t bound, const char* keyword,
  const char* what, std::string& error)
{
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    if (ids[i] < 0 || static_cast<std::size_t>(ids[i]) >= bound)
    {
      error = std::string(keyword) + ": " + what + " " + std::to_string(std::int64_t(ids[i]) + 1) +
        " of entry " + std::to_string(i + 1) + " is out of range 1.." + std::to_string(bound);
      return false;
    }
  }
  return true;
}

template <std::size_t N>
void writeElements(GammaOutput& out, int code, const std::vector<std::array<int, N>>& cells,
  const std::vector<int>& refs)
{
  if (cells.empty())
  {
    return;
  }
  out.beginKeyword(code, cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    for (int id : cells[i])
    {
      out.writeInt(std::int64_t(id) + 1);
    }
    out.writeInt(refs.empty() ? 0 : refs[i]);
    out.endLine();
  }
}

void writeIds(GammaOutput& out, int code, const std::vector<int>& ids)
{
  if (ids.empty())
  {
    return;
  }
  out.beginKeyword(code, ids.size());
  for (int id : ids)
  {
    out.writeInt(std::int64_t(id) + 1);
    out.endLine();
  }
}

std::string format(const GammaMesh& mesh, bool binary, int version)
{
  GammaOutput out(binary, version);
  out.writeDimension(3);
  if (!mesh.vertices.empty())
  {
    out.beginKeyword(gammaio::kVertices, mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    {
      out.writeReal(mesh.vertices[i].x());
      out.writeReal(mesh.vertices[i].y());
      out.writeReal(mesh.vertices[i].z());
      out.writeInt(mesh.vertexRefs.empty() ? 0 : mesh.vertexRefs[i]);
      out.endLine();
    }
  }
  writeElements<2>(out, gammaio::kEdges, mesh.edges, mesh.edgeRefs);
  writeElements<3>(out, gammaio::kTriangles, mesh.triangles, mesh.triangleRefs);
  writeElements<4>(out, gammaio::kTetrahedra, mesh.tets, mesh.tetRefs);
  writeIds(out, gammaio::kCorners, mesh.corners);
  writeIds(out, gammaio::kRidges, mesh.ridges);
  return out.finish();
}
} // namespace

bool isGammaBinaryPath(const std::string& path)
{
  auto ends = [&path](const char* suffix)
  {
    const std::string s(suffix);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".meshb") || ends(".solb");
}

bool readGammaFileBytes(const std::string& path, std::string& bytes, std::string& error)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
  {
    error = "cannot open " + path;
    return false;
  }
  const std::streamoff size = file.tellg();
  if (size < 0)
  {
    error = "cannot read the size of " + path;
    return false;
  }
  bytes.resize(static_cast<std::size_t>(size));
  file.seekg(0);
  if (!file.read(&bytes[0], size))
  {
    error = "cannot read " + path;
    return false;
  }
  return true;
}

bool writeGammaFileBytes(const std::string& path, const std::string& bytes, std::string& error)
{
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file || !file.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) ||
    !file.flush())
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool parseGammaMesh(
  const char* data, std::size_t size, GammaMesh& mesh, std::string& error, GammaFileInfo* info)
{
  mesh = GammaMesh();
  if (info)
  {
    *info = GammaFileInfo();
  }
  try
  {
    GammaInput in(data, size);
    parse(in, mesh, info);
  }
  catch (const GammaFormatError& e)
  {
    error = e.what();
    mesh = GammaMesh();
    return false;
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while reading the mesh";
    mesh = GammaMesh();
    return false;
  }
  if (!validateGammaMesh(mesh, error))
  {
    mesh = GammaMesh();
    return false;
  }
  return true;
}

bool readGammaMesh(
  const std::string& path, GammaMesh& mesh, std::string& error, GammaFileInfo* info)
{
  std::string bytes;
  if (!readGammaFileBytes(path, bytes, error))
  {
    mesh = GammaMesh();
    return false;
  }
  if (!parseGammaMesh(bytes.data(), bytes.size(), mesh, error, info))
  {
    error = path + ": " + error;
    return false;
  }
  return true;
}

bool validateGammaMesh(const GammaMesh& mesh, std::string& error)
{
  const std::size_t nv = mesh.vertices.size();
  if (!mesh.vertexRefs.empty() && mesh.vertexRefs.size() != nv)
  {
    error = "Vertices: " + std::to_string(mesh.vertexRefs.size()) + " refs for " +
      std::to_string(nv) + " vertices";
    return false;
  }
  return checkIds<4>(mesh.tets, mesh.tetRefs, nv, "Tetrahedra", "tetrahedron", error) &&
    checkIds<3>(mesh.triangles, mesh.triangleRefs, nv, "Triangles", "triangle", error) &&
    checkIds<2>(mesh.edges, mesh.edgeRefs, nv, "Edges", "edge", error) &&
    checkList(mesh.corners, nv, "Corners", "vertex index", error) &&
    checkList(mesh.ridges, mesh.edges.size(), "Ridges", "edge index", error);
}

bool formatGammaMesh(
  const GammaMesh& mesh, const GammaWriteOptions& options, std::string& bytes, std::string& error)
{
  if (!validateGammaMesh(mesh, error))
  {
    return false;
  }
  try
  {
    if (options.version == 0)
    {
      try
      {
        bytes = format(mesh, options.binary, 2);
      }
      catch (const GammaFormatError&)
      {
        bytes = format(mesh, options.binary, 3);
      }
    }
    else
    {
      bytes = format(mesh, options.binary, options.version);
    }
  }
  catch (const GammaFormatError& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

bool writeGammaMesh(const std::string& path, const GammaMesh& mesh,
  const GammaWriteOptions& options, std::string& error)
{
  std::string bytes;
  return formatGammaMesh(mesh, options, bytes, error) && writeGammaFileBytes(path, bytes, error);
}

} // namespace metricalign
