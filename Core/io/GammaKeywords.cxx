#include "io/GammaKeywords.h"

#include <cctype>

namespace metricalign
{
namespace gammaio
{
namespace
{
// Index = keyword code, as in the GMF specification. Empty names are reserved codes.
constexpr const char* kNames[] = { "", "MeshVersionFormatted", "", "Dimension", "Vertices", "Edges",
  "Triangles", "Quadrilaterals", "Tetrahedra", "Prisms", "Hexahedra", "", "", "Corners", "Ridges",
  "RequiredVertices", "RequiredEdges", "RequiredTriangles", "RequiredQuadrilaterals",
  "TangentAtEdgeVertices", "NormalAtVertices", "NormalAtTriangleVertices",
  "NormalAtQuadrilateralVertices", "AngleOfCornerBound", "TrianglesP2", "EdgesP2", "SolAtPyramids",
  "QuadrilateralsQ2", "ISolAtPyramids", "SubDomainFromGeom", "TetrahedraP2", "Fault_NearTri",
  "Fault_Inter", "HexahedraQ2", "ExtraVerticesAtEdges", "ExtraVerticesAtTriangles",
  "ExtraVerticesAtQuadrilaterals", "ExtraVerticesAtTetrahedra", "ExtraVerticesAtPrisms",
  "ExtraVerticesAtHexahedra", "VerticesOnGeometricVertices", "VerticesOnGeometricEdges",
  "VerticesOnGeometricTriangles", "VerticesOnGeometricQuadrilaterals", "EdgesOnGeometricEdges",
  "Fault_FreeEdge", "Polyhedra", "Polygons", "Fault_Overlap", "Pyramids", "BoundingBox", "",
  "PrivateTable", "Fault_BadShape", "End", "TrianglesOnGeometricTriangles",
  "TrianglesOnGeometricQuadrilaterals", "QuadrilateralsOnGeometricTriangles",
  "QuadrilateralsOnGeometricQuadrilaterals", "Tangents", "Normals", "TangentAtVertices",
  "SolAtVertices", "SolAtEdges", "SolAtTriangles", "SolAtQuadrilaterals", "SolAtTetrahedra",
  "SolAtPrisms", "SolAtHexahedra", "DSolAtVertices", "ISolAtVertices", "ISolAtEdges",
  "ISolAtTriangles", "ISolAtQuadrilaterals", "ISolAtTetrahedra", "ISolAtPrisms", "ISolAtHexahedra",
  "Iterations", "Time", "Fault_SmallTri", "CoarseHexahedra", "Comments", "PeriodicVertices",
  "PeriodicEdges", "PeriodicTriangles", "PeriodicQuadrilaterals", "PrismsP2", "PyramidsP2",
  "QuadrilateralsQ3", "QuadrilateralsQ4", "TrianglesP3", "TrianglesP4", "EdgesP3", "EdgesP4",
  "IRefGroups", "DRefGroups", "TetrahedraP3", "TetrahedraP4", "HexahedraQ3", "HexahedraQ4",
  "PyramidsP3", "PyramidsP4", "PrismsP3" };
constexpr std::size_t kNameCount = sizeof(kNames) / sizeof(kNames[0]);

// Later GMF keywords, recognised by name so that ASCII files holding them are skipped over.
constexpr const char* kLaterNames[] = { "PrismsP4", "BezierBasis", "ByteFlow",
  "FloatingPointPrecision", "ReferenceStrings" };
constexpr const char* kLaterPrefixes[] = { "HOSolAt" };
constexpr const char* kLaterSuffixes[] = { "Ordering", "NodesPositions", "ReferenceElement" };

bool equalNoCase(std::string_view a, const char* b)
{
  std::size_t i = 0;
  for (; i < a.size() && b[i] != '\0'; ++i)
  {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
      std::tolower(static_cast<unsigned char>(b[i])))
    {
      return false;
    }
  }
  return i == a.size() && b[i] == '\0';
}
} // namespace

std::string keywordName(int code)
{
  if (code >= 0 && static_cast<std::size_t>(code) < kNameCount && kNames[code][0] != '\0')
  {
    return kNames[static_cast<std::size_t>(code)];
  }
  return "keyword " + std::to_string(code);
}

int keywordCode(std::string_view word)
{
  for (std::size_t code = 1; code < kNameCount; ++code)
  {
    if (kNames[code][0] != '\0' && equalNoCase(word, kNames[code]))
    {
      return static_cast<int>(code);
    }
  }
  for (const char* name : kLaterNames)
  {
    if (equalNoCase(word, name))
    {
      return kNamedKeyword;
    }
  }
  for (const char* prefix : kLaterPrefixes)
  {
    const std::size_t n = std::char_traits<char>::length(prefix);
    if (word.size() > n && equalNoCase(word.substr(0, n), prefix))
    {
      return kNamedKeyword;
    }
  }
  for (const char* suffix : kLaterSuffixes)
  {
    const std::size_t n = std::char_traits<char>::length(suffix);
    if (word.size() > n && equalNoCase(word.substr(word.size() - n), suffix))
    {
      return kNamedKeyword;
    }
  }
  return 0;
}

BinaryLayout binaryLayout(int version)
{
  BinaryLayout layout;
  layout.intBytes = version >= 4 ? 8 : 4;
  layout.realBytes = version == 1 ? 4 : 8;
  layout.positionBytes = version >= 3 ? 8 : 4;
  layout.countBytes = version >= 4 ? 8 : 4;
  return layout;
}

} // namespace gammaio
} // namespace metricalign
