/// \file GammaMesh.h
/// \brief Tetrahedral meshes in the Gamma mesh format (.mesh ASCII, .meshb binary, versions 1
/// to 4; the format of libMeshb, Mmg, refine and the UGAWG benchmarks).
///
/// Entities: Vertices, Tetrahedra, Triangles and Edges with their integer references, Corners
/// (vertex ids) and Ridges (edge ids). Other keywords are skipped and listed in
/// GammaFileInfo::skippedKeywords. Ids are 0-based in memory and 1-based in files. Only
/// Dimension 3 is supported. Reading never trusts a count: counts are checked against the bytes
/// left before anything is allocated, and every element id is checked against the vertex count.
#pragma once

#include "metric/Metric.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace metricalign
{

/// \brief A Gamma mesh held as plain arrays (refs are parallel to their entity arrays).
struct GammaMesh
{
  std::vector<Vec3> vertices;
  std::vector<int> vertexRefs;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> tetRefs;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleRefs;
  std::vector<std::array<int, 2>> edges;
  std::vector<int> edgeRefs;
  std::vector<int> corners; ///< vertex ids
  std::vector<int> ridges;  ///< edge ids
};

/// \brief How a file was (or is to be) stored.
struct GammaFileInfo
{
  bool binary = false;
  int version = 0;
  std::vector<std::string> skippedKeywords; ///< keywords present but not read, e.g. "Hexahedra"
};

/// \brief Writing choices. version 0 picks the smallest version that holds the data: 2 (32-bit
/// ints, 64-bit reals), else 3 (files over 2 GiB). Version 1 stores reals in single precision.
struct GammaWriteOptions
{
  bool binary = true;
  int version = 0;
};

/// True when the path ends with .meshb or .solb (binary), false for .mesh / .sol.
bool isGammaBinaryPath(const std::string& path);

/// Reads a .mesh/.meshb file (ASCII or binary is detected from the content). On failure returns
/// false, leaves `mesh` empty and sets `error` ("Tetrahedra: vertex index 9 of tetrahedron 3 is
/// out of range 1..8 (line 40)").
bool readGammaMesh(
  const std::string& path, GammaMesh& mesh, std::string& error, GammaFileInfo* info = nullptr);
/// The same from bytes in memory.
bool parseGammaMesh(const char* data, std::size_t size, GammaMesh& mesh, std::string& error,
  GammaFileInfo* info = nullptr);

/// Checks that refs arrays match their entities (or are empty) and every id is in range.
bool validateGammaMesh(const GammaMesh& mesh, std::string& error);

/// Writes the mesh (missing refs are written as 0). Returns false with `error` when the mesh is
/// invalid, does not fit the version or the file cannot be written.
bool writeGammaMesh(const std::string& path, const GammaMesh& mesh,
  const GammaWriteOptions& options, std::string& error);
/// The same into bytes in memory.
bool formatGammaMesh(
  const GammaMesh& mesh, const GammaWriteOptions& options, std::string& bytes, std::string& error);

/// Whole file into memory; false with `error` when it cannot be read.
bool readGammaFileBytes(const std::string& path, std::string& bytes, std::string& error);
/// Bytes to a file; false with `error` when it cannot be written.
bool writeGammaFileBytes(const std::string& path, const std::string& bytes, std::string& error);

} // namespace metricalign
