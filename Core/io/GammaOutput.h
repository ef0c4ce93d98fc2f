/// \file GammaOutput.h
/// \brief Builds the bytes of a Gamma mesh or solution file, ASCII or binary (version 1..4,
/// little endian), keyword by keyword; binary next-keyword positions are patched as it goes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace metricalign
{
namespace gammaio
{

/// \brief Writes keywords and values; throws GammaFormatError when a value or the file size
/// does not fit the chosen version (e.g. more than 2 GiB with 32-bit positions).
class GammaOutput
{
public:
  /// Writes the header (binary code word and version, or "MeshVersionFormatted N").
  GammaOutput(bool binary, int version);

  void writeDimension(int dimension);
  void beginKeyword(int code, std::size_t count);
  void beginSolutionKeyword(int code, std::size_t count, const std::vector<int>& types);
  void writeInt(std::int64_t value);
  void writeReal(double value);
  void endLine();
  /// Writes "End" and hands over the bytes.
  std::string finish();

private:
  void startKeyword(int code);
  void putWord(std::uint64_t word, std::size_t bytes);
  void putText(const char* text, std::size_t size);

  bool binary_;
  int version_;
  std::string bytes_;
  std::size_t pendingPosition_ = 0; ///< where the previous keyword's next position goes (0: none)
};

} // namespace gammaio
} // namespace metricalign
