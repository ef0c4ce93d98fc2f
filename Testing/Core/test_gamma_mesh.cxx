// Gamma mesh format: round trips for every version and storage, known hand-written files
// (Mmg/refine style), the symmetric tensor order, and every corruption class.
#include "io/GammaMesh.h"
#include "io/GammaSolution.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

using namespace metricalign;

namespace
{

/// Two tets sharing face (1,2,3) of a bipyramid; every value is exact in single precision.
GammaMesh bipyramid()
{
  GammaMesh m;
  m.vertices = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.5, 0.5, 0.5) };
  m.vertexRefs = { 1, 2, 3, 4, 5 };
  m.tets = { { { 0, 1, 2, 3 } }, { { 1, 2, 3, 4 } } };
  m.tetRefs = { 7, 8 };
  m.triangles = { { { 0, 2, 1 } }, { { 0, 1, 3 } }, { { 0, 3, 2 } } };
  m.triangleRefs = { 10, 11, 12 };
  m.edges = { { { 0, 1 } }, { { 0, 2 } }, { { 0, 3 } } };
  m.edgeRefs = { 20, 21, -22 };
  m.corners = { 0 };
  m.ridges = { 0, 1, 2 };
  return m;
}

void expectEqual(const GammaMesh& a, const GammaMesh& b)
{
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
  {
    EXPECT_EQ(a.vertices[i], b.vertices[i]) << i;
  }
  EXPECT_EQ(a.vertexRefs, b.vertexRefs);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.tetRefs, b.tetRefs);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangleRefs, b.triangleRefs);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edgeRefs, b.edgeRefs);
  EXPECT_EQ(a.corners, b.corners);
  EXPECT_EQ(a.ridges, b.ridges);
}

std::string encode(const GammaMesh& mesh, bool binary, int version)
{
  std::string bytes, error;
  EXPECT_TRUE(formatGammaMesh(mesh, { binary, version }, bytes, error)) << error;
  return bytes;
}

bool parses(const std::string& bytes, std::string* error = nullptr)
{
  GammaMesh mesh;
  std::string e;
  const bool ok = parseGammaMesh(bytes.data(), bytes.size(), mesh, e);
  if (error)
  {
    *error = e;
  }
  if (!ok)
  {
    EXPECT_FALSE(e.empty());
    EXPECT_TRUE(mesh.vertices.empty() && mesh.tets.empty());
  }
  return ok;
}

std::uint32_t word32(const std::string& b, std::size_t at)
{
  std::uint32_t w = 0;
  for (int i = 3; i >= 0; --i)
  {
    w = (w << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  }
  return w;
}

void setWord32(std::string& b, std::size_t at, std::uint32_t w)
{
  for (std::size_t i = 0; i < 4; ++i)
  {
    b[at + i] = static_cast<char>((w >> (8 * i)) & 0xffu);
  }
}

void setWord64(std::string& b, std::size_t at, std::uint64_t w)
{
  for (std::size_t i = 0; i < 8; ++i)
  {
    b[at + i] = static_cast<char>((w >> (8 * i)) & 0xffu);
  }
}

/// Byte offset of the Vertices count in a binary file written by formatGammaMesh.
std::size_t verticesCountOffset(int version)
{
  const std::size_t pos = version >= 3 ? 8 : 4;
  const std::size_t vertices = 8 + (4 + pos + 4); // header, then Dimension
  return vertices + 4 + pos;
}

const char* kMmgStyle = R"(MeshVersionFormatted 2

Dimension
3
# a comment line, then a keyword Mmg writes that we skip
Vertices
4
0 0 0 1
1 0 0 1
0 1 0 2
0 0 1 3

RequiredVertices
2
1
2

Tetrahedra
1
1 2 3 4 5

Triangles
2
1 2 3 4
1 2 4 4

Normals
1
0 0 1
NormalAtVertices
1
1 1

Corners
1
1
End
)";

} // namespace

TEST(GammaMesh, RoundTripEveryVersionAsciiAndBinary)
{
  const GammaMesh mesh = bipyramid();
  for (bool binary : { false, true })
  {
    for (int version = 1; version <= 4; ++version)
    {
      const std::string bytes = encode(mesh, binary, version);
      GammaMesh back;
      std::string error;
      GammaFileInfo info;
      ASSERT_TRUE(parseGammaMesh(bytes.data(), bytes.size(), back, error, &info))
        << "binary " << binary << " version " << version << ": " << error;
      EXPECT_EQ(info.binary, binary);
      EXPECT_EQ(info.version, version);
      EXPECT_TRUE(info.skippedKeywords.empty());
      expectEqual(mesh, back);
    }
  }
}

TEST(GammaMesh, DoublePrecisionSurvivesExactly)
{
  GammaMesh mesh = bipyramid();
  mesh.vertices[4] = Vec3(0.1, 1.0 / 3.0, 2.0 / 3.0 + 1e-13);
  for (bool binary : { false, true })
  {
    for (int version = 2; version <= 4; ++version)
    {
      GammaMesh back;
      std::string error;
      const std::string bytes = encode(mesh, binary, version);
      ASSERT_TRUE(parseGammaMesh(bytes.data(), bytes.size(), back, error)) << error;
      EXPECT_EQ(back.vertices[4], mesh.vertices[4]);
    }
  }
  // Version 1 keeps single precision only.
  GammaMesh back;
  std::string error;
  const std::string bytes = encode(mesh, true, 1);
  ASSERT_TRUE(parseGammaMesh(bytes.data(), bytes.size(), back, error)) << error;
  EXPECT_EQ(back.vertices[4].x(), static_cast<double>(0.1f));
}

TEST(GammaMesh, BinaryLayoutPerVersion)
{
  const GammaMesh mesh = bipyramid();
  for (int version = 1; version <= 4; ++version)
  {
    const std::string b = encode(mesh, true, version);
    EXPECT_EQ(word32(b, 0), 1u);
    EXPECT_EQ(word32(b, 4), static_cast<std::uint32_t>(version));
    EXPECT_EQ(word32(b, 8), 3u); // Dimension
    const std::size_t pos = version >= 3 ? 8 : 4;
    EXPECT_EQ(word32(b, 12), 8 + 4 + pos + 4); // next keyword right after the dimension value
    EXPECT_EQ(word32(b, 12 + pos), 3u);
    EXPECT_EQ(word32(b, 8 + 4 + pos + 4), 4u); // Vertices
    EXPECT_EQ(word32(b, verticesCountOffset(version)), 5u);
    // File size: header, keyword headers and lines of the right word sizes.
    const std::size_t intB = version >= 4 ? 8 : 4, realB = version == 1 ? 4 : 8;
    const std::size_t countB = version >= 4 ? 8 : 4, head = 4 + pos;
    const std::size_t expected = 8 + (head + 4) + (head + countB + 5 * (3 * realB + intB)) +
      (head + countB + 3 * 3 * intB) + (head + countB + 3 * 4 * intB) +
      (head + countB + 2 * 5 * intB) + (head + countB + 1 * intB) + (head + countB + 3 * intB) +
      head;
    EXPECT_EQ(b.size(), expected) << "version " << version;
  }
}

TEST(GammaMesh, BigEndianFileReads)
{
  // Hand-built big-endian version 2 file: one vertex, End.
  std::string b;
  auto be32 = [&b](std::uint32_t w)
  {
    for (int i = 3; i >= 0; --i)
      b.push_back(static_cast<char>((w >> (8 * i)) & 0xffu));
  };
  auto be64 = [&b](double d)
  {
    std::uint64_t w;
    std::memcpy(&w, &d, 8);
    for (int i = 7; i >= 0; --i)
      b.push_back(static_cast<char>((w >> (8 * i)) & 0xffu));
  };
  be32(1);
  be32(2);
  be32(3);
  be32(20);
  be32(3);
  be32(4);
  be32(20 + 12 + 28);
  be32(1);
  be64(1.5);
  be64(-2.0);
  be64(0.25);
  be32(9);
  be32(54);
  be32(0);
  GammaMesh mesh;
  std::string error;
  ASSERT_TRUE(parseGammaMesh(b.data(), b.size(), mesh, error)) << error;
  ASSERT_EQ(mesh.vertices.size(), 1u);
  EXPECT_EQ(mesh.vertices[0], Vec3(1.5, -2.0, 0.25));
  EXPECT_EQ(mesh.vertexRefs[0], 9);
}

TEST(GammaMesh, HandWrittenMmgStyleAscii)
{
  GammaMesh mesh;
  std::string error;
  GammaFileInfo info;
  ASSERT_TRUE(parseGammaMesh(kMmgStyle, std::strlen(kMmgStyle), mesh, error, &info)) << error;
  EXPECT_FALSE(info.binary);
  EXPECT_EQ(info.version, 2);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Vec3(0, 0, 1));
  EXPECT_EQ(mesh.vertexRefs, (std::vector<int>{ 1, 1, 2, 3 }));
  ASSERT_EQ(mesh.tets.size(), 1u);
  EXPECT_EQ(mesh.tets[0], (std::array<int, 4>{ { 0, 1, 2, 3 } }));
  EXPECT_EQ(mesh.tetRefs[0], 5);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1], (std::array<int, 3>{ { 0, 1, 3 } }));
  EXPECT_EQ(mesh.triangleRefs, (std::vector<int>{ 4, 4 }));
  EXPECT_EQ(mesh.corners, (std::vector<int>{ 0 }));
  EXPECT_EQ(info.skippedKeywords,
    (std::vector<std::string>{ "RequiredVertices", "Normals", "NormalAtVertices" }));
}

TEST(GammaMesh, RefineStyleAsciiWithoutEndAndMixedCase)
{
  const std::string text = "MeshVersionFormatted 2\nDimension 3\nvertices 3\n0 0 0 0\n1 0 0 0\n"
                           "0 1 0 0\nEdges 1\n1 2 3\ntriangles\n1\n1 2 3 1\n";
  GammaMesh mesh;
  std::string error;
  ASSERT_TRUE(parseGammaMesh(text.data(), text.size(), mesh, error)) << error;
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.edges.size(), 1u);
  EXPECT_EQ(mesh.edgeRefs[0], 3);
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(GammaMesh, FileRoundTripByExtension)
{
  const GammaMesh mesh = bipyramid();
  for (const char* name : { "gamma_test_rt.mesh", "gamma_test_rt.meshb" })
  {
    const std::string path = testing::TempDir() + name;
    std::string error;
    ASSERT_TRUE(writeGammaMesh(path, mesh, { isGammaBinaryPath(path), 0 }, error)) << error;
    GammaMesh back;
    GammaFileInfo info;
    ASSERT_TRUE(readGammaMesh(path, back, error, &info)) << error;
    EXPECT_EQ(info.binary, isGammaBinaryPath(path));
    EXPECT_EQ(info.version, 2);
    expectEqual(mesh, back);
    std::remove(path.c_str());
  }
  GammaMesh none;
  std::string error;
  EXPECT_FALSE(readGammaMesh("/nonexistent/dir/x.meshb", none, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

TEST(GammaMesh, BadKeywords)
{
  std::string error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nTetrahedrra\n0\n", &error));
  EXPECT_NE(error.find("after Dimension: unknown keyword 'Tetrahedrra'"), std::string::npos)
    << error;
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_FALSE(parses("Dimension 3\nVertices 0\n", &error));
  EXPECT_NE(error.find("MeshVersionFormatted"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 7\nDimension 3\n", &error));
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 2\n", &error));
  EXPECT_NE(error.find("dimension 2"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nVertices 0\n", &error));
  EXPECT_NE(error.find("before Dimension"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\n", &error));
  EXPECT_FALSE(
    parses("MeshVersionFormatted 2\nDimension 3\nVertices 1\n0 0 0 1\nVertices 0\n", &error));
  EXPECT_NE(error.find("twice"), std::string::npos) << error;
  EXPECT_FALSE(parses("", &error));

  std::string b = encode(bipyramid(), true, 2);
  setWord32(b, 20, 9999); // the Vertices keyword code
  EXPECT_FALSE(parses(b, &error));
  EXPECT_NE(error.find("bad keyword code 9999"), std::string::npos) << error;
  b = encode(bipyramid(), true, 2);
  setWord32(b, 4, 5); // version
  EXPECT_FALSE(parses(b, &error));
  EXPECT_NE(error.find("version 5"), std::string::npos) << error;
}

TEST(GammaMesh, WrongSizes)
{
  std::string error;
  // ASCII: count larger than the data, then smaller.
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nVertices 3\n0 0 0 1\n1 0 0 1\n"
                      "Tetrahedra 0\n",
    &error));
  EXPECT_NE(error.find("Vertices"), std::string::npos) << error;
  EXPECT_FALSE(
    parses("MeshVersionFormatted 2\nDimension 3\nVertices 1\n0 0 0 1\n1 0 0 1\n", &error));
  EXPECT_NE(error.find("where a keyword was expected"), std::string::npos) << error;
  // A line with a value missing.
  EXPECT_FALSE(parses(
    "MeshVersionFormatted 2\nDimension 3\nVertices 2\n0 0 0 1\n1 0 0\nEdges 1\n1 2 0\n", &error));
  // Not a number.
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nVertices 1\n0 zero 0 1\n", &error));
  EXPECT_NE(error.find("expected a number, got 'zero'"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nVertices 1\n0 0 0 1.5\n", &error));
  EXPECT_NE(error.find("integer"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nVertices 1\n0 nan 0 1\n", &error));
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;

  for (int version = 1; version <= 4; ++version)
  {
    const std::size_t at = verticesCountOffset(version);
    std::string b = encode(bipyramid(), true, version);
    setWord32(b, at, 4); // one line short: data ends before the next keyword
    EXPECT_FALSE(parses(b, &error)) << version;
    EXPECT_NE(error.find("unread"), std::string::npos) << error;
    b = encode(bipyramid(), true, version);
    setWord32(b, at, 6); // one line too many
    EXPECT_FALSE(parses(b, &error)) << version;
    EXPECT_NE(error.find("Vertices: count 6"), std::string::npos) << error;
    // Next keyword position pointing backwards, beyond the end, and negative.
    const std::size_t posAt = at - (version >= 3 ? 8 : 4);
    for (std::uint64_t bad : { std::uint64_t(10), std::uint64_t(1) << 30, ~std::uint64_t(0) })
    {
      b = encode(bipyramid(), true, version);
      if (version >= 3)
        setWord64(b, posAt, bad);
      else
        setWord32(b, posAt, static_cast<std::uint32_t>(bad));
      EXPECT_FALSE(parses(b, &error));
      EXPECT_NE(error.find("next keyword position"), std::string::npos) << error;
    }
  }
}

TEST(GammaMesh, TruncatedAtEveryByte)
{
  for (int version = 1; version <= 4; ++version)
  {
    const std::string b = encode(bipyramid(), true, version);
    ASSERT_TRUE(parses(b));
    for (std::size_t n = 0; n < b.size(); ++n)
    {
      std::string error;
      // A fresh copy of exactly n bytes so that any overread is seen by sanitizers.
      const std::string cut = b.substr(0, n);
      EXPECT_FALSE(parses(cut, &error)) << "version " << version << " cut at " << n;
    }
  }
  // ASCII truncations may still be valid files, but must never crash.
  const std::string text = encode(bipyramid(), false, 2);
  int failures = 0;
  for (std::size_t n = 0; n < text.size(); ++n)
  {
    failures += parses(text.substr(0, n)) ? 0 : 1;
  }
  EXPECT_GT(failures, static_cast<int>(text.size() / 2));
}

TEST(GammaMesh, HugeCounts)
{
  std::string error;
  EXPECT_FALSE(
    parses("MeshVersionFormatted 2\nDimension 3\nVertices 1000000000000\n0 0 0 1\n", &error));
  EXPECT_NE(error.find("count 1000000000000"), std::string::npos) << error;
  EXPECT_FALSE(parses("MeshVersionFormatted 2\nDimension 3\nVertices -1\n", &error));
  EXPECT_NE(error.find("negative count"), std::string::npos) << error;
  EXPECT_FALSE(
    parses("MeshVersionFormatted 2\nDimension 3\nVertices 99999999999999999999999\n", &error));
  for (int version = 1; version <= 4; ++version)
  {
    std::string b = encode(bipyramid(), true, version);
    const std::size_t at = verticesCountOffset(version);
    if (version >= 4)
      setWord64(b, at, std::uint64_t(1) << 62);
    else
      setWord32(b, at, 0x7fffffffu);
    EXPECT_FALSE(parses(b, &error));
    EXPECT_NE(error.find("Vertices: count"), std::string::npos) << error;
    b = encode(bipyramid(), true, version);
    setWord32(b, at, 0x80000000u); // negative as a 32-bit count, huge as the low half of 64
    EXPECT_FALSE(parses(b, &error));
  }
}

TEST(GammaMesh, BadVertexIndicesInElements)
{
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices 4\n0 0 0 0\n1 0 0 0\n"
                           "0 1 0 0\n0 0 1 0\n";
  std::string error;
  EXPECT_TRUE(parses(head + "Tetrahedra 1\n1 2 3 4 0\n", &error)) << error;
  EXPECT_FALSE(parses(head + "Tetrahedra 1\n1 2 3 0 0\n", &error));
  EXPECT_NE(error.find("vertex index 0"), std::string::npos) << error;
  EXPECT_FALSE(parses(head + "Tetrahedra 1\n1 -2 3 4 0\n", &error));
  EXPECT_NE(error.find("vertex index -2"), std::string::npos) << error;
  EXPECT_FALSE(parses(head + "Tetrahedra 2\n1 2 3 4 0\n1 2 3 5 0\n", &error));
  EXPECT_NE(error.find("vertex index 5 of tetrahedron 2 is out of range 1..4"), std::string::npos)
    << error;
  EXPECT_FALSE(parses(head + "Triangles 1\n1 2 9 0\n", &error));
  EXPECT_NE(error.find("Triangles"), std::string::npos) << error;
  EXPECT_FALSE(parses(head + "Edges 1\n1 4294967297 0\n", &error));
  EXPECT_FALSE(parses(head + "Corners 1\n5\n", &error));
  EXPECT_NE(error.find("Corners"), std::string::npos) << error;
  EXPECT_FALSE(parses(head + "Edges 1\n1 2 0\nRidges 1\n2\n", &error));
  EXPECT_NE(error.find("Ridges: edge index 2"), std::string::npos) << error;
  EXPECT_FALSE(parses(head + "Tetrahedra 1\n1 2 3 4 99999999999\n", &error));
  EXPECT_NE(error.find("reference"), std::string::npos) << error;
  // Elements before their vertices are fine when the ids are in range at the end.
  EXPECT_TRUE(parses("MeshVersionFormatted 2\nDimension 3\nEdges 1\n1 2 0\nVertices 2\n"
                     "0 0 0 0\n1 0 0 0\n",
    &error))
    << error;

  for (int version = 1; version <= 4; ++version)
  {
    GammaMesh mesh = bipyramid();
    std::string b = encode(mesh, true, version);
    const std::size_t intB = version >= 4 ? 8 : 4;
    const std::size_t tetData = b.size() - (4 + (version >= 3 ? 8 : 4))  // End
      - (4 + (version >= 3 ? 8 : 4) + (version >= 4 ? 8 : 4) + 3 * intB) // Ridges
      - (4 + (version >= 3 ? 8 : 4) + (version >= 4 ? 8 : 4) + intB)     // Corners
      - 2 * 5 * intB;
    for (std::int64_t bad : { std::int64_t(0), std::int64_t(-1), std::int64_t(6) })
    {
      std::string c = b;
      if (version >= 4)
        setWord64(c, tetData, static_cast<std::uint64_t>(bad));
      else
        setWord32(c, tetData, static_cast<std::uint32_t>(bad));
      EXPECT_FALSE(parses(c, &error)) << version << " " << bad;
      EXPECT_NE(error.find("Tetrahedra"), std::string::npos) << error;
    }
  }
}

TEST(GammaMesh, WriterRefusesInvalidMeshes)
{
  GammaMesh mesh = bipyramid();
  mesh.tets[1][3] = 5;
  std::string bytes, error;
  EXPECT_FALSE(formatGammaMesh(mesh, { true, 2 }, bytes, error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  mesh = bipyramid();
  mesh.tetRefs.pop_back();
  EXPECT_FALSE(formatGammaMesh(mesh, { false, 2 }, bytes, error));
  mesh = bipyramid();
  EXPECT_FALSE(formatGammaMesh(mesh, { true, 5 }, bytes, error));
  // Missing refs are written as zeros.
  mesh.tetRefs.clear();
  ASSERT_TRUE(formatGammaMesh(mesh, { true, 2 }, bytes, error)) << error;
  GammaMesh back;
  ASSERT_TRUE(parseGammaMesh(bytes.data(), bytes.size(), back, error)) << error;
  EXPECT_EQ(back.tetRefs, (std::vector<int>{ 0, 0 }));
}

TEST(GammaSolution, TensorOrderConversion)
{
  const std::array<double, 6> file{ { 11, 12, 22, 13, 23, 33 } };
  const std::array<double, 6> ours = gammaTensorToMetricOrder(file);
  EXPECT_EQ(ours, (std::array<double, 6>{ { 11, 22, 33, 12, 23, 13 } }));
  EXPECT_EQ(metricOrderToGammaTensor(ours), file);

  const std::string text = "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n2\n2 1 3\n"
                           "5 11 12 22 13 23 33\n-1 1 0 2 0 0 3\nEnd\n";
  GammaSolution sol;
  std::string error;
  ASSERT_TRUE(parseGammaSolution(text.data(), text.size(), sol, error)) << error;
  EXPECT_EQ(sol.types, (std::vector<int>{ 1, 3 }));
  EXPECT_EQ(sol.numVertices, 2u);
  EXPECT_EQ(sol.stride(), 7u);
  EXPECT_EQ(gammaSolutionOffset(sol, 1), 1u);
  EXPECT_EQ(sol.values, (std::vector<double>{ 5, 11, 22, 33, 12, 23, 13, -1, 1, 2, 3, 0, 0, 0 }));
  std::string bytes;
  ASSERT_TRUE(formatGammaSolution(sol, { false, 2 }, bytes, error)) << error;
  EXPECT_NE(bytes.find("5 11 12 22 13 23 33"), std::string::npos) << bytes;
}

TEST(GammaSolution, RoundTripEveryVersionAndType)
{
  GammaSolution sol;
  sol.types = { GammaScalar, GammaVector, GammaSymmetricTensor, GammaMatrix };
  sol.numVertices = 3;
  for (std::size_t i = 0; i < sol.numVertices * sol.stride(); ++i)
  {
    sol.values.push_back(0.25 * static_cast<double>(i) - 3.0);
  }
  for (bool binary : { false, true })
  {
    for (int version = 1; version <= 4; ++version)
    {
      std::string bytes, error;
      ASSERT_TRUE(formatGammaSolution(sol, { binary, version }, bytes, error)) << error;
      GammaSolution back;
      GammaFileInfo info;
      ASSERT_TRUE(parseGammaSolution(bytes.data(), bytes.size(), back, error, &info)) << error;
      EXPECT_EQ(info.version, version);
      EXPECT_EQ(back.types, sol.types);
      EXPECT_EQ(back.numVertices, sol.numVertices);
      EXPECT_EQ(back.values, sol.values);
      if (binary)
      {
        for (std::size_t n = 0; n < bytes.size(); ++n)
        {
          GammaSolution cut;
          const std::string part = bytes.substr(0, n);
          EXPECT_FALSE(parseGammaSolution(part.data(), part.size(), cut, error)) << n;
        }
      }
    }
  }
  const std::string path = testing::TempDir() + "gamma_test_rt.solb";
  std::string error;
  ASSERT_TRUE(writeGammaSolution(path, sol, { true, 0 }, error)) << error;
  GammaSolution back;
  ASSERT_TRUE(readGammaSolution(path, back, error)) << error;
  EXPECT_EQ(back.values, sol.values);
  std::remove(path.c_str());
}

TEST(GammaSolution, BadSolutions)
{
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n";
  GammaSolution sol;
  std::string error;
  auto bad = [&](const std::string& text)
  { return !parseGammaSolution(text.data(), text.size(), sol, error); };
  EXPECT_TRUE(bad(head + "1\n1 7\n0\n"));
  EXPECT_NE(error.find("solution type 7"), std::string::npos) << error;
  EXPECT_TRUE(bad(head + "1\n0\n"));
  EXPECT_TRUE(bad(head + "1\n100000 1\n"));
  EXPECT_TRUE(bad(head + "1000000000\n1 3\n1 2 3 4 5 6\n"));
  EXPECT_NE(error.find("count 1000000000"), std::string::npos) << error;
  EXPECT_TRUE(bad(head + "2\n1 2\n1 2 3\n"));
  EXPECT_TRUE(bad("MeshVersionFormatted 2\nDimension 3\nSolAtTetrahedra\n1\n1 1\n0\n"));
  EXPECT_NE(error.find("SolAtVertices: missing"), std::string::npos) << error;
  EXPECT_FALSE(bad("MeshVersionFormatted 2\nDimension 3\nTime 1.5\nSolAtVertices\n1\n1 1\n4\n"))
    << error;
  EXPECT_EQ(sol.values, (std::vector<double>{ 4 }));
  GammaSolution wrong;
  wrong.types = { GammaScalar };
  wrong.numVertices = 2;
  wrong.values = { 1.0 };
  std::string bytes;
  EXPECT_FALSE(formatGammaSolution(wrong, { true, 2 }, bytes, error));
}

TEST(GammaSolution, LaterLibMeshbKeywordsAreSkipped)
{
  // Newer libMeshb writers append keywords such as ReferenceStrings (with words in its data).
  const std::string text = "MeshVersionFormatted 2\n\nDimension 3\n\nSolAtVertices\n2\n3 1 2 1\n"
                           "\n1 2 3 4 5\n6 7 8 9 10\n\nReferenceStrings\n2\n62 1 pressure\n"
                           "62 2 velocity\nTetrahedraP2Ordering\n1\n0 0 0 1\nEnd\n";
  GammaSolution sol;
  std::string error;
  GammaFileInfo info;
  ASSERT_TRUE(parseGammaSolution(text.data(), text.size(), sol, error, &info)) << error;
  EXPECT_EQ(sol.types, (std::vector<int>{ 1, 2, 1 }));
  EXPECT_EQ(sol.values, (std::vector<double>{ 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 }));
  EXPECT_EQ(
    info.skippedKeywords, (std::vector<std::string>{ "ReferenceStrings", "TetrahedraP2Ordering" }));
}
