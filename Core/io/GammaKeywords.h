/// \file GammaKeywords.h
/// \brief Keyword codes and names of the Gamma mesh format (libMeshb/GMF) and the sizes of
/// binary words per file version.
///
/// Binary words per version (libMeshb specification):
///   version | integers | reals | keyword positions | line counts
///      1    |  32 bit  | 32 bit|      32 bit       |   32 bit
///      2    |  32 bit  | 64 bit|      32 bit       |   32 bit
///      3    |  32 bit  | 64 bit|      64 bit       |   32 bit
///      4    |  64 bit  | 64 bit|      64 bit       |   64 bit
/// The endianness word, the version, the dimension value and the solution type words are
/// always 32 bit.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace metricalign
{
namespace gammaio
{

/// The keyword codes this project reads or writes (the rest are recognised and skipped).
enum KeywordCode : int
{
  kMeshVersionFormatted = 1,
  kDimension = 3,
  kVertices = 4,
  kEdges = 5,
  kTriangles = 6,
  kTetrahedra = 8,
  kCorners = 13,
  kRidges = 14,
  kEnd = 54,
  kSolAtVertices = 62
};

/// keywordCode() of a GMF keyword name known here without its code (newer libMeshb keywords such
/// as ReferenceStrings or the high-order ones); only ASCII files name keywords.
constexpr int kNamedKeyword = 1000;

/// Largest binary keyword code accepted (and skipped when unknown); larger codes are corrupt.
constexpr int kMaxKeywordCode = 255;

/// Name of a keyword code ("Tetrahedra"), or "keyword <code>" when the code has no name.
std::string keywordName(int code);

/// Code of a keyword name (case-insensitive), kNamedKeyword for a GMF name known without its
/// code, or 0 when the word is not a GMF keyword.
int keywordCode(std::string_view word);

/// Word sizes of a binary file of the given version (1..4).
struct BinaryLayout
{
  std::size_t intBytes = 4;
  std::size_t realBytes = 8;
  std::size_t positionBytes = 4;
  std::size_t countBytes = 4;
};
BinaryLayout binaryLayout(int version);

} // namespace gammaio
} // namespace metricalign
