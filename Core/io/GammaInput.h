/// \file GammaInput.h
/// \brief Bounds-checked cursor over the bytes of a Gamma mesh or solution file, ASCII or
/// binary (any version 1..4, either endianness), walking keyword by keyword.
///
/// Every count is checked against the bytes that remain before anything is allocated: a binary
/// keyword of n lines of b bytes needs n*b bytes before its next-keyword position, an ASCII one at
/// least 2 bytes per value. Every failure throws GammaFormatError naming the keyword and the
/// place (line for ASCII, byte offset for binary).
#pragma once

#include "io/GammaKeywords.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace metricalign
{
namespace gammaio
{

/// A malformed, truncated or unsupported file (the message is ready for the user).
class GammaFormatError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// \brief Reads keywords and their values from an in-memory file.
class GammaInput
{
public:
  GammaInput(const char* data, std::size_t size);

  /// Binary: the endianness word (1) and the version; ASCII: "MeshVersionFormatted N".
  void readHeader();
  bool binary() const { return binary_; }
  int version() const { return version_; }

  /// Moves to the next keyword; false at "End" (or, in ASCII, at the end of the file).
  bool nextKeyword();
  int code() const { return code_; }
  std::string name() const;

  /// The line count of the current keyword, checked against the bytes left for lines of
  /// `intsPerLine` integers and `realsPerLine` reals.
  std::size_t readCount(std::size_t intsPerLine, std::size_t realsPerLine);
  /// readCount in two steps, for solutions whose line size is known only after the types
  /// that follow the count.
  std::int64_t readRawCount();
  std::size_t checkCount(std::int64_t count, std::size_t intsPerLine, std::size_t realsPerLine);
  /// The solution header: number of fields, then one type per field (1..4 each).
  std::vector<int> readSolutionTypes();
  /// The value of "Dimension" (a 32-bit word in every binary version).
  int readDimensionValue();
  std::int64_t readInt();
  double readReal();

  /// Jumps over the current keyword (binary: to its next-keyword position; ASCII: to the next
  /// word that is a keyword name).
  void skipKeyword();
  /// Binary: checks that the keyword's data ends exactly at its next-keyword position.
  void finishKeyword();

  /// Throws GammaFormatError "<keyword>: <message> (<place>)".
  [[noreturn]] void fail(const std::string& message) const;

private:
  std::uint64_t readBinaryWord(std::size_t bytes);
  std::int32_t readInt32();
  bool nextBinaryKeyword();
  bool nextTextKeyword();
  void skipSpace();
  std::string_view readToken();
  std::string place() const;

  const char* data_;
  std::size_t size_;
  std::size_t cursor_ = 0;
  bool binary_ = false;
  bool littleEndian_ = true;
  int version_ = 0;
  BinaryLayout layout_;
  int code_ = 0;
  std::string word_; ///< ASCII: the current keyword as written
  int previousCode_ = 0;
  std::string previousName_; ///< the keyword before the current one, for messages
  bool headerRead_ = false;
  std::size_t keywordEnd_ = 0; ///< binary: next-keyword position, or the file size
  bool lastKeyword_ = false;   ///< binary: the current keyword had next position 0
  bool finished_ = false;
};

} // namespace gammaio
} // namespace metricalign
