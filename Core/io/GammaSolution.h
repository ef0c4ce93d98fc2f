/// \file GammaSolution.h
/// \brief Solutions at vertices in the Gamma format (.sol ASCII, .solb binary; keyword
/// SolAtVertices): scalars, vectors, symmetric tensors and full matrices, 3D.
///
/// Symmetric tensors are stored in files as the lower triangle row by row,
///   (m11, m12, m22, m13, m23, m33),
/// and in memory in MetricAlign's order (VTK's), (XX, YY, ZZ, XY, YZ, XZ); the conversion
/// happens here and nowhere else. Matrices (type 4) keep the file's row-major 9 values.
#pragma once

#include "io/GammaMesh.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace metricalign
{

/// Solution field types of the format.
enum GammaSolutionType : int
{
  GammaScalar = 1,
  GammaVector = 2,
  GammaSymmetricTensor = 3,
  GammaMatrix = 4
};

/// \brief Fields at vertices: `values` holds numVertices rows of stride() values, each row the
/// fields in `types` order (symmetric tensors in XX, YY, ZZ, XY, YZ, XZ order).
struct GammaSolution
{
  std::vector<int> types;
  std::size_t numVertices = 0;
  std::vector<double> values;
  /// Values per vertex (sum of gammaSolutionComponents over types).
  std::size_t stride() const;
};

/// Values per vertex of one field type in 3D: 1, 3, 6 or 9; 0 for an unknown type.
std::size_t gammaSolutionComponents(int type);
/// Offset of field `field` within a vertex row.
std::size_t gammaSolutionOffset(const GammaSolution& solution, std::size_t field);

/// (m11, m12, m22, m13, m23, m33) -> (XX, YY, ZZ, XY, YZ, XZ).
std::array<double, 6> gammaTensorToMetricOrder(const std::array<double, 6>& gamma);
/// (XX, YY, ZZ, XY, YZ, XZ) -> (m11, m12, m22, m13, m23, m33).
std::array<double, 6> metricOrderToGammaTensor(const std::array<double, 6>& metric);

/// Reads the SolAtVertices of a .sol/.solb file (other keywords are skipped).
bool readGammaSolution(const std::string& path, GammaSolution& solution, std::string& error,
  GammaFileInfo* info = nullptr);
bool parseGammaSolution(const char* data, std::size_t size, GammaSolution& solution,
  std::string& error, GammaFileInfo* info = nullptr);

/// Writes Dimension 3 and SolAtVertices (version 0: 2, or 3 over 2 GiB).
bool writeGammaSolution(const std::string& path, const GammaSolution& solution,
  const GammaWriteOptions& options, std::string& error);
bool formatGammaSolution(const GammaSolution& solution, const GammaWriteOptions& options,
  std::string& bytes, std::string& error);

} // namespace metricalign
