#include "io/GammaInput.h"

#include <charconv>
#include <cstring>
#include <limits>

namespace metricalign
{
namespace gammaio
{
namespace
{
constexpr std::size_t kMaxSolutionFields = 1000;

bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::string shortened(std::string_view token)
{
  return token.size() > 24 ? std::string(token.substr(0, 24)) + "..." : std::string(token);
}

bool looksNumeric(std::string_view token)
{
  const char c = token.empty() ? 'x' : token[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}
} // namespace

GammaInput::GammaInput(const char* data, std::size_t size)
  : data_(data)
  , size_(size)
{
  // The binary code word 1 in either byte order; no text file starts with these bytes.
  if (size_ >= 4)
  {
    const auto* b = reinterpret_cast<const unsigned char*>(data_);
    if (b[0] == 1 && b[1] == 0 && b[2] == 0 && b[3] == 0)
    {
      binary_ = true;
      littleEndian_ = true;
    }
    else if (b[0] == 0 && b[1] == 0 && b[2] == 0 && b[3] == 1)
    {
      binary_ = true;
      littleEndian_ = false;
    }
  }
}

std::string GammaInput::name() const
{
  return code_ == kNamedKeyword ? word_ : keywordName(code_);
}

void GammaInput::fail(const std::string& message) const
{
  std::string what = name();
  if (code_ == 0)
  {
    what = !headerRead_    ? std::string("header")
      : previousCode_ != 0 ? "after " + keywordName(previousCode_)
                           : "file";
  }
  throw GammaFormatError(what + ": " + message + " (" + place() + ")");
}

std::string GammaInput::place() const
{
  if (binary_)
  {
    return "byte " + std::to_string(cursor_);
  }
  std::size_t line = 1;
  for (std::size_t i = 0; i < cursor_ && i < size_; ++i)
  {
    line += data_[i] == '\n' ? 1 : 0;
  }
  return "line " + std::to_string(line);
}

std::uint64_t GammaInput::readBinaryWord(std::size_t bytes)
{
  const std::size_t limit = code_ == 0 ? size_ : keywordEnd_;
  if (cursor_ > limit || limit - cursor_ < bytes)
  {
    fail(limit == size_ ? "the file is truncated" : "the data runs past the next keyword position");
  }
  const auto* b = reinterpret_cast<const unsigned char*>(data_ + cursor_);
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < bytes; ++i)
  {
    const std::size_t k = littleEndian_ ? bytes - 1 - i : i;
    word = (word << 8) | b[k];
  }
  cursor_ += bytes;
  return word;
}

std::int32_t GammaInput::readInt32()
{
  const auto word = static_cast<std::uint32_t>(readBinaryWord(4));
  std::int32_t value = 0;
  std::memcpy(&value, &word, sizeof value);
  return value;
}

void GammaInput::readHeader()
{
  if (binary_)
  {
    cursor_ = 4;
    version_ = readInt32();
    if (version_ < 1 || version_ > 4)
    {
      fail("unsupported binary version " + std::to_string(version_) + " (expected 1 to 4)");
    }
    layout_ = binaryLayout(version_);
    headerRead_ = true;
    return;
  }
  const std::string first(readToken());
  if (keywordCode(first) != kMeshVersionFormatted)
  {
    fail("not a Gamma mesh file: it starts neither with the binary code word 1 nor with "
         "'MeshVersionFormatted'");
  }
  code_ = kMeshVersionFormatted;
  const std::int64_t v = readInt();
  if (v < 1 || v > 4)
  {
    fail("unsupported version " + std::to_string(v) + " (expected 1 to 4)");
  }
  version_ = static_cast<int>(v);
  code_ = 0;
  headerRead_ = true;
}

bool GammaInput::nextKeyword()
{
  if (finished_)
  {
    return false;
  }
  return binary_ ? nextBinaryKeyword() : nextTextKeyword();
}

bool GammaInput::nextBinaryKeyword()
{
  if (lastKeyword_)
  {
    finished_ = true;
    return false;
  }
  previousCode_ = code_;
  previousName_ = name();
  code_ = 0;
  const std::size_t start = cursor_;
  const std::int32_t code = readInt32();
  if (code < 1 || code > kMaxKeywordCode)
  {
    cursor_ = start;
    fail("bad keyword code " + std::to_string(code));
  }
  code_ = code;
  keywordEnd_ = size_;
  const std::uint64_t raw = readBinaryWord(layout_.positionBytes);
  // Positions are signed words: a 32-bit one is sign-extended like libMeshb does.
  const std::int64_t next = layout_.positionBytes == 4
    ? static_cast<std::int64_t>(static_cast<std::int32_t>(static_cast<std::uint32_t>(raw)))
    : static_cast<std::int64_t>(raw);
  if (code_ == kEnd)
  {
    finished_ = true;
    return false;
  }
  if (next == 0)
  {
    lastKeyword_ = true;
  }
  else if (next < 0 || static_cast<std::uint64_t>(next) > size_ ||
    static_cast<std::size_t>(next) <= cursor_)
  {
    fail("next keyword position " + std::to_string(next) + " is outside (" +
      std::to_string(cursor_) + ", " + std::to_string(size_) + "]");
  }
  else
  {
    keywordEnd_ = static_cast<std::size_t>(next);
  }
  return true;
}

bool GammaInput::nextTextKeyword()
{
  previousCode_ = code_;
  previousName_ = name();
  code_ = 0;
  skipSpace();
  if (cursor_ >= size_)
  {
    finished_ = true;
    return false;
  }
  const std::size_t start = cursor_;
  const std::string_view word = readToken();
  const int code = keywordCode(word);
  if (code == 0)
  {
    cursor_ = start;
    fail(looksNumeric(word) ? "unexpected value '" + shortened(word) +
          "' where a keyword was expected (a count smaller than the data?)"
                            : "unknown keyword '" + shortened(word) + "'");
  }
  code_ = code;
  word_ = std::string(word);
  if (code_ == kEnd)
  {
    finished_ = true;
    return false;
  }
  return true;
}

std::size_t GammaInput::readCount(std::size_t intsPerLine, std::size_t realsPerLine)
{
  return checkCount(readRawCount(), intsPerLine, realsPerLine);
}

std::int64_t GammaInput::readRawCount()
{
  if (binary_)
  {
    return layout_.countBytes == 4 ? readInt32() : static_cast<std::int64_t>(readBinaryWord(8));
  }
  return readInt();
}

std::size_t GammaInput::checkCount(
  std::int64_t count, std::size_t intsPerLine, std::size_t realsPerLine)
{
  if (count < 0)
  {
    fail("negative count " + std::to_string(count));
  }
  const auto n = static_cast<std::uint64_t>(count);
  std::uint64_t available = 0;
  std::uint64_t lineSize = 0;
  if (binary_)
  {
    available = keywordEnd_ - cursor_;
    lineSize = intsPerLine * layout_.intBytes + realsPerLine * layout_.realBytes;
  }
  else
  {
    // "v v v ... v": every value takes a digit and a separator, the last one no separator.
    available = size_ - cursor_ + 1;
    lineSize = 2 * (intsPerLine + realsPerLine);
  }
  if (lineSize > 0 && n > available / lineSize)
  {
    fail("count " + std::to_string(count) + " needs more data than the " +
      std::to_string(size_ - cursor_) + " bytes left (truncated file or corrupt count)");
  }
  if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
  {
    fail("count " + std::to_string(count) + " exceeds the supported 2^31-1 entities");
  }
  return static_cast<std::size_t>(n);
}

std::vector<int> GammaInput::readSolutionTypes()
{
  const std::int64_t fields = binary_ ? readInt32() : readInt();
  if (fields < 1 || static_cast<std::size_t>(fields) > kMaxSolutionFields)
  {
    fail("number of solution fields " + std::to_string(fields) + " is not in [1, " +
      std::to_string(kMaxSolutionFields) + "]");
  }
  std::vector<int> types;
  for (std::int64_t i = 0; i < fields; ++i)
  {
    const std::int64_t type = binary_ ? readInt32() : readInt();
    if (type < 1 || type > 4)
    {
      fail("solution type " + std::to_string(type) +
        " is not 1 (scalar), 2 (vector), 3 (symmetric tensor) or 4 (matrix)");
    }
    types.push_back(static_cast<int>(type));
  }
  return types;
}

int GammaInput::readDimensionValue()
{
  const std::int64_t d = binary_ ? readInt32() : readInt();
  if (d < std::numeric_limits<int>::min() || d > std::numeric_limits<int>::max())
  {
    fail("dimension " + std::to_string(d) + " is not an int");
  }
  return static_cast<int>(d);
}

std::int64_t GammaInput::readInt()
{
  if (binary_)
  {
    if (layout_.intBytes == 4)
    {
      return readInt32();
    }
    return static_cast<std::int64_t>(readBinaryWord(8));
  }
  const std::string_view token = readToken();
  const char* begin = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
  const char* end = token.data() + token.size();
  std::int64_t value = 0;
  const auto result = std::from_chars(begin, end, value);
  if (token.empty() || result.ec != std::errc() || result.ptr != end)
  {
    fail(token.empty() ? std::string("the file ends where an integer was expected")
                       : "expected an integer, got '" + shortened(token) + "'");
  }
  return value;
}

double GammaInput::readReal()
{
  if (binary_)
  {
    if (layout_.realBytes == 4)
    {
      const auto word = static_cast<std::uint32_t>(readBinaryWord(4));
      float value = 0.0f;
      std::memcpy(&value, &word, sizeof value);
      return value;
    }
    const std::uint64_t word = readBinaryWord(8);
    double value = 0.0;
    std::memcpy(&value, &word, sizeof value);
    return value;
  }
  const std::string_view token = readToken();
  const char* begin = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
  const char* end = token.data() + token.size();
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  if (token.empty() || result.ec != std::errc() || result.ptr != end)
  {
    fail(token.empty() ? std::string("the file ends where a number was expected")
                       : "expected a number, got '" + shortened(token) + "'");
  }
  return value;
}

void GammaInput::skipKeyword()
{
  if (binary_)
  {
    if (lastKeyword_)
    {
      finished_ = true;
    }
    cursor_ = keywordEnd_;
    return;
  }
  // No line count is trusted here: values run until the next word that names a keyword.
  while (true)
  {
    skipSpace();
    if (cursor_ >= size_)
    {
      return;
    }
    const std::size_t start = cursor_;
    if (keywordCode(readToken()) != 0)
    {
      cursor_ = start;
      return;
    }
  }
}

void GammaInput::finishKeyword()
{
  if (binary_ && !lastKeyword_ && cursor_ != keywordEnd_)
  {
    fail(std::to_string(keywordEnd_ - cursor_) +
      " bytes left unread before the next keyword (wrong count or line size)");
  }
}

void GammaInput::skipSpace()
{
  while (cursor_ < size_)
  {
    const char c = data_[cursor_];
    if (c == '#')
    {
      while (cursor_ < size_ && data_[cursor_] != '\n')
      {
        ++cursor_;
      }
    }
    else if (isSpace(c))
    {
      ++cursor_;
    }
    else
    {
      return;
    }
  }
}

std::string_view GammaInput::readToken()
{
  skipSpace();
  const std::size_t start = cursor_;
  while (cursor_ < size_ && !isSpace(data_[cursor_]) && data_[cursor_] != '#')
  {
    ++cursor_;
  }
  return std::string_view(data_ + start, cursor_ - start);
}

} // namespace gammaio
} // namespace metricalign
