#include "io/GammaOutput.h"

#include "io/GammaInput.h"
#include "io/GammaKeywords.h"

#include <charconv>
#include <cstring>
#include <limits>

namespace metricalign
{
namespace gammaio
{
namespace
{
constexpr std::int64_t kInt32Max = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t kInt32Min = std::numeric_limits<std::int32_t>::min();
} // namespace

GammaOutput::GammaOutput(bool binary, int version)
  : binary_(binary)
  , version_(version)
{
  if (version_ < 1 || version_ > 4)
  {
    throw GammaFormatError("version " + std::to_string(version_) + " is not 1 to 4");
  }
  if (binary_)
  {
    putWord(1, 4);
    putWord(static_cast<std::uint32_t>(version_), 4);
  }
  else
  {
    const std::string header = "MeshVersionFormatted " + std::to_string(version_) + "\n";
    putText(header.data(), header.size());
  }
}

void GammaOutput::putWord(std::uint64_t word, std::size_t bytes)
{
  for (std::size_t i = 0; i < bytes; ++i)
  {
    bytes_.push_back(static_cast<char>((word >> (8 * i)) & 0xffu));
  }
}

void GammaOutput::putText(const char* text, std::size_t size)
{
  bytes_.append(text, size);
}

void GammaOutput::startKeyword(int code)
{
  if (binary_)
  {
    const BinaryLayout layout = binaryLayout(version_);
    if (pendingPosition_ != 0)
    {
      const std::size_t here = bytes_.size();
      if (layout.positionBytes == 4 && here > static_cast<std::size_t>(kInt32Max))
      {
        throw GammaFormatError("the file exceeds 2 GiB, more than version " +
          std::to_string(version_) + " can address: use version 3 or 4");
      }
      for (std::size_t i = 0; i < layout.positionBytes; ++i)
      {
        bytes_[pendingPosition_ + i] = static_cast<char>((here >> (8 * i)) & 0xffu);
      }
    }
    putWord(static_cast<std::uint32_t>(code), 4);
    pendingPosition_ = bytes_.size();
    putWord(0, layout.positionBytes);
  }
  else
  {
    const std::string line = "\n" + keywordName(code) + "\n";
    putText(line.data(), line.size());
  }
}

void GammaOutput::writeDimension(int dimension)
{
  startKeyword(kDimension);
  if (binary_)
  {
    putWord(static_cast<std::uint32_t>(dimension), 4);
  }
  else
  {
    const std::string line = std::to_string(dimension) + "\n";
    putText(line.data(), line.size());
  }
}

void GammaOutput::beginKeyword(int code, std::size_t count)
{
  startKeyword(code);
  if (binary_)
  {
    if (version_ < 4)
    {
      if (count > static_cast<std::size_t>(kInt32Max))
      {
        throw GammaFormatError(keywordName(code) + ": more than 2^31-1 lines need version 4");
      }
      putWord(static_cast<std::uint32_t>(count), 4);
    }
    else
    {
      putWord(static_cast<std::uint64_t>(count), 8);
    }
  }
  else
  {
    const std::string line = std::to_string(count) + "\n";
    putText(line.data(), line.size());
  }
}

void GammaOutput::beginSolutionKeyword(int code, std::size_t count, const std::vector<int>& types)
{
  beginKeyword(code, count);
  if (binary_)
  {
    putWord(static_cast<std::uint32_t>(types.size()), 4);
    for (int type : types)
    {
      putWord(static_cast<std::uint32_t>(type), 4);
    }
  }
  else
  {
    std::string line = std::to_string(types.size());
    for (int type : types)
    {
      line += " " + std::to_string(type);
    }
    line += "\n";
    putText(line.data(), line.size());
  }
}

void GammaOutput::writeInt(std::int64_t value)
{
  if (binary_)
  {
    if (version_ < 4)
    {
      if (value > kInt32Max || value < kInt32Min)
      {
        throw GammaFormatError("integer " + std::to_string(value) + " needs version 4");
      }
      putWord(static_cast<std::uint32_t>(static_cast<std::int32_t>(value)), 4);
    }
    else
    {
      putWord(static_cast<std::uint64_t>(value), 8);
    }
    return;
  }
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  putText(text, static_cast<std::size_t>(result.ptr - text));
  bytes_.push_back(' ');
}

void GammaOutput::writeReal(double value)
{
  // Version 1 stores single precision; the ASCII text then carries the float's digits only.
  const bool single = version_ == 1;
  if (binary_)
  {
    if (single)
    {
      const float f = static_cast<float>(value);
      std::uint32_t word = 0;
      std::memcpy(&word, &f, sizeof word);
      putWord(word, 4);
    }
    else
    {
      std::uint64_t word = 0;
      std::memcpy(&word, &value, sizeof word);
      putWord(word, 8);
    }
    return;
  }
  char text[64];
  // Shortest text that reads back to the same bits.
  const auto result = single ? std::to_chars(text, text + sizeof text, static_cast<float>(value))
                             : std::to_chars(text, text + sizeof text, value);
  putText(text, static_cast<std::size_t>(result.ptr - text));
  bytes_.push_back(' ');
}

void GammaOutput::endLine()
{
  if (!binary_)
  {
    if (!bytes_.empty() && bytes_.back() == ' ')
    {
      bytes_.back() = '\n';
    }
    else
    {
      bytes_.push_back('\n');
    }
  }
}

std::string GammaOutput::finish()
{
  startKeyword(kEnd);
  return std::move(bytes_);
}

} // namespace gammaio
} // namespace metricalign
