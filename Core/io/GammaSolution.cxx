#include "io/GammaSolution.h"

#include "io/GammaInput.h"
#include "io/GammaKeywords.h"
#include "io/GammaOutput.h"

namespace metricalign
{
namespace
{
using gammaio::GammaFormatError;
using gammaio::GammaInput;
using gammaio::GammaOutput;

/// Position in our order of each file slot: m11->XX, m12->XY, m22->YY, m13->XZ, m23->YZ, m33->ZZ.
constexpr std::array<std::size_t, 6> kFileSlotToMetric{ { 0, 3, 1, 5, 4, 2 } };

std::size_t strideOf(const std::vector<int>& types)
{
  std::size_t stride = 0;
  for (int type : types)
  {
    stride += gammaSolutionComponents(type);
  }
  return stride;
}

void readSolution(GammaInput& in, GammaSolution& solution)
{
  const std::int64_t count = in.readRawCount();
  const std::vector<int> types = in.readSolutionTypes();
  const std::size_t stride = strideOf(types);
  const std::size_t n = in.checkCount(count, 0, stride);
  solution.types = types;
  solution.numVertices = n;
  solution.values.resize(n * stride);
  double* row = solution.values.data();
  for (std::size_t i = 0; i < n; ++i, row += stride)
  {
    std::size_t offset = 0;
    for (int type : types)
    {
      const std::size_t components = gammaSolutionComponents(type);
      for (std::size_t c = 0; c < components; ++c)
      {
        const std::size_t slot = type == GammaSymmetricTensor ? kFileSlotToMetric[c] : c;
        row[offset + slot] = in.readReal();
      }
      offset += components;
    }
  }
}

void parse(GammaInput& in, GammaSolution& solution, GammaFileInfo* info)
{
  in.readHeader();
  bool haveDimension = false;
  bool haveSolution = false;
  while (in.nextKeyword())
  {
    if (in.code() == gammaio::kDimension)
    {
      const int dimension = in.readDimensionValue();
      if (dimension != 3)
      {
        in.fail("dimension " + std::to_string(dimension) + " is not supported (3D only)");
      }
      haveDimension = true;
    }
    else if (in.code() == gammaio::kSolAtVertices)
    {
      if (!haveDimension)
      {
        in.fail("found before Dimension");
      }
      if (haveSolution)
      {
        in.fail("the keyword appears twice");
      }
      readSolution(in, solution);
      haveSolution = true;
    }
    else
    {
      if (info)
      {
        info->skippedKeywords.push_back(in.name());
      }
      in.skipKeyword();
      continue;
    }
    in.finishKeyword();
  }
  if (!haveSolution)
  {
    throw GammaFormatError("SolAtVertices: missing (solutions at other entities are not read)");
  }
  if (info)
  {
    info->binary = in.binary();
    info->version = in.version();
  }
}

std::string format(const GammaSolution& solution, bool binary, int version)
{
  GammaOutput out(binary, version);
  out.writeDimension(3);
  const std::size_t stride = solution.stride();
  out.beginSolutionKeyword(gammaio::kSolAtVertices, solution.numVertices, solution.types);
  const double* row = solution.values.data();
  for (std::size_t i = 0; i < solution.numVertices; ++i, row += stride)
  {
    std::size_t offset = 0;
    for (int type : solution.types)
    {
      const std::size_t components = gammaSolutionComponents(type);
      for (std::size_t c = 0; c < components; ++c)
      {
        const std::size_t slot = type == GammaSymmetricTensor ? kFileSlotToMetric[c] : c;
        out.writeReal(row[offset + slot]);
      }
      offset += components;
    }
    out.endLine();
  }
  return out.finish();
}
} // namespace

std::size_t GammaSolution::stride() const
{
  return strideOf(types);
}

std::size_t gammaSolutionComponents(int type)
{
  switch (type)
  {
    case GammaScalar:
      return 1;
    case GammaVector:
      return 3;
    case GammaSymmetricTensor:
      return 6;
    case GammaMatrix:
      return 9;
    default:
      return 0;
  }
}

std::size_t gammaSolutionOffset(const GammaSolution& solution, std::size_t field)
{
  std::size_t offset = 0;
  for (std::size_t i = 0; i < field && i < solution.types.size(); ++i)
  {
    offset += gammaSolutionComponents(solution.types[i]);
  }
  return offset;
}

std::array<double, 6> gammaTensorToMetricOrder(const std::array<double, 6>& gamma)
{
  std::array<double, 6> metric{};
  for (std::size_t c = 0; c < 6; ++c)
  {
    metric[kFileSlotToMetric[c]] = gamma[c];
  }
  return metric;
}

std::array<double, 6> metricOrderToGammaTensor(const std::array<double, 6>& metric)
{
  std::array<double, 6> gamma{};
  for (std::size_t c = 0; c < 6; ++c)
  {
    gamma[c] = metric[kFileSlotToMetric[c]];
  }
  return gamma;
}

bool parseGammaSolution(const char* data, std::size_t size, GammaSolution& solution,
  std::string& error, GammaFileInfo* info)
{
  solution = GammaSolution();
  if (info)
  {
    *info = GammaFileInfo();
  }
  try
  {
    GammaInput in(data, size);
    parse(in, solution, info);
  }
  catch (const GammaFormatError& e)
  {
    error = e.what();
    solution = GammaSolution();
    return false;
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while reading the solution";
    solution = GammaSolution();
    return false;
  }
  return true;
}

bool readGammaSolution(
  const std::string& path, GammaSolution& solution, std::string& error, GammaFileInfo* info)
{
  std::string bytes;
  if (!readGammaFileBytes(path, bytes, error))
  {
    solution = GammaSolution();
    return false;
  }
  if (!parseGammaSolution(bytes.data(), bytes.size(), solution, error, info))
  {
    error = path + ": " + error;
    return false;
  }
  return true;
}

bool formatGammaSolution(const GammaSolution& solution, const GammaWriteOptions& options,
  std::string& bytes, std::string& error)
{
  if (solution.types.empty())
  {
    error = "SolAtVertices: no field to write";
    return false;
  }
  for (int type : solution.types)
  {
    if (gammaSolutionComponents(type) == 0)
    {
      error = "SolAtVertices: unknown solution type " + std::to_string(type);
      return false;
    }
  }
  if (solution.values.size() != solution.numVertices * solution.stride())
  {
    error = "SolAtVertices: " + std::to_string(solution.values.size()) + " values for " +
      std::to_string(solution.numVertices) + " vertices of " + std::to_string(solution.stride()) +
      " values each";
    return false;
  }
  try
  {
    if (options.version == 0)
    {
      try
      {
        bytes = format(solution, options.binary, 2);
      }
      catch (const GammaFormatError&)
      {
        bytes = format(solution, options.binary, 3);
      }
    }
    else
    {
      bytes = format(solution, options.binary, options.version);
    }
  }
  catch (const GammaFormatError& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

bool writeGammaSolution(const std::string& path, const GammaSolution& solution,
  const GammaWriteOptions& options, std::string& error)
{
  std::string bytes;
  return formatGammaSolution(solution, options, bytes, error) &&
    writeGammaFileBytes(path, bytes, error);
}

} // namespace metricalign
