#include "mesh/BoundarySurface.h"
#include "mesh/CellTetrahedralizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace metricalign;

namespace
{

/// vtkCellArray-like storage for building test inputs.
struct CellList
{
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  std::vector<unsigned char> types;

  void add(unsigned char type, std::vector<std::int64_t> ids)
  {
    connectivity.insert(connectivity.end(), ids.begin(), ids.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
  }
  CellArrays arrays() const
  {
    return CellArrays{ offsets.data(), connectivity.data(), types.data(), types.size() };
  }
};

/// Appends a polyhedron given by its faces (VTK's face-stream layout) to cells, stream and
/// locations.
void addPolyhedron(CellList& cells, std::vector<std::int64_t>& stream,
  std::vector<std::int64_t>& locations, const std::vector<std::vector<std::int64_t>>& faces)
{
  locations.push_back(static_cast<std::int64_t>(stream.size()));
  stream.push_back(static_cast<std::int64_t>(faces.size()));
  std::vector<std::int64_t> all;
  for (const auto& f : faces)
  {
    stream.push_back(static_cast<std::int64_t>(f.size()));
    stream.insert(stream.end(), f.begin(), f.end());
    all.insert(all.end(), f.begin(), f.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  cells.add(kVtkPolyhedron, all);
}

/// The cells' arrays with the face stream of their polyhedra.
CellArrays withFaces(const CellList& cells, const std::vector<std::int64_t>& stream,
  const std::vector<std::int64_t>& locations)
{
  CellArrays arrays = cells.arrays();
  arrays.faceStream = stream.data();
  arrays.faceLocations = locations.data();
  arrays.faceStreamSize = stream.size();
  return arrays;
}

using Tri = std::array<int, 3>;

Tri sorted(Tri t)
{
  std::sort(t.begin(), t.end());
  return t;
}

std::set<Tri> allTetFaces(const TetMesh& mesh)
{
  std::set<Tri> faces;
  for (const auto& t : mesh.tets)
  {
    for (int i = 0; i < 4; ++i)
    {
      faces.insert(sorted(tetFace(t, i)));
    }
  }
  return faces;
}

/// Every quad face must be split by the diagonal through its smallest id (the conformity rule).
void expectQuadFollowsRule(const std::set<Tri>& faces, std::array<int, 4> q)
{
  const int m = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
  std::rotate(q.begin(), q.begin() + m, q.end());
  EXPECT_TRUE(faces.count(sorted({ { q[0], q[1], q[2] } })));
  EXPECT_TRUE(faces.count(sorted({ { q[0], q[2], q[3] } })));
}

struct MeshCheck
{
  std::size_t boundaryFaces;
  double volume;
};

/// Positive tets, manifold and consistently oriented; returns boundary count and volume.
MeshCheck checkMesh(const TetMesh& mesh)
{
  EXPECT_EQ(countNonPositiveTets(mesh), 0u);
  FaceAdjacencyStats stats;
  buildFaceAdjacency(mesh, stats);
  EXPECT_EQ(stats.nonManifoldFaces, 0u);
  EXPECT_EQ(stats.misorientedFaces, 0u);
  return MeshCheck{ stats.boundaryFaces, totalVolume(mesh) };
}

/// n^3 unit-spaced hexahedra (VTK order) on [0,n]^3, point ids relabelled by perm.
struct Grid
{
  std::vector<Vec3> points;
  CellList cells;
  std::vector<std::array<int, 8>> hexes;
};

Grid hexGrid(int n, const std::vector<int>& perm, bool mirrored, bool voxels)
{
  Grid g;
  const int m = n + 1;
  const auto id = [&](int i, int j, int k)
  { return perm[static_cast<std::size_t>(i + m * (j + m * k))]; };
  g.points.resize(static_cast<std::size_t>(m * m * m));
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        g.points[static_cast<std::size_t>(id(i, j, k))] = Vec3(i, j, k);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        std::array<int, 8> h{ { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) } };
        g.hexes.push_back(h);
        std::vector<std::int64_t> ids(h.begin(), h.end());
        if (mirrored)
        {
          std::rotate(ids.begin(), ids.begin() + 4, ids.end());
        }
        if (voxels)
        {
          std::swap(ids[2], ids[3]);
          std::swap(ids[6], ids[7]);
        }
        g.cells.add(voxels ? kVtkVoxel : kVtkHexahedron, ids);
      }
  return g;
}

const std::array<std::array<int, 4>, 6> kHexQuads{ { { { 0, 3, 2, 1 } }, { { 4, 5, 6, 7 } },
  { { 0, 1, 5, 4 } }, { { 1, 2, 6, 5 } }, { { 2, 3, 7, 6 } }, { { 3, 0, 4, 7 } } } };

void checkGrid(const Grid& g, int n, bool mirrored)
{
  const TetrahedralizeResult r = tetrahedralizeCells(g.points, g.cells.arrays());
  ASSERT_TRUE(r.ok) << r.message;
  const std::size_t cells = static_cast<std::size_t>(n * n * n);
  EXPECT_EQ(r.mesh.tets.size(), 6 * cells);
  EXPECT_EQ(r.parentCell.size(), r.mesh.tets.size());
  EXPECT_EQ(r.invertedCells, mirrored ? cells : 0u);
  EXPECT_EQ(r.steinerPoints, 0u);
  EXPECT_EQ(r.degenerateTets, 0u);
  EXPECT_EQ(r.mesh.points.size(), g.points.size());
  const MeshCheck c = checkMesh(r.mesh);
  EXPECT_NEAR(c.volume, n * n * n, 1e-12);
  // A non-conforming interior quad would leave 4 extra boundary triangles.
  EXPECT_EQ(c.boundaryFaces, static_cast<std::size_t>(12 * n * n));
  const std::set<Tri> faces = allTetFaces(r.mesh);
  for (const auto& h : g.hexes)
  {
    for (const auto& q : kHexQuads)
    {
      expectQuadFollowsRule(faces, { { h[q[0]], h[q[1]], h[q[2]], h[q[3]] } });
    }
  }
  // Each tet lies in its parent hexahedron.
  for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
  {
    const auto& h = g.hexes[static_cast<std::size_t>(r.parentCell[t])];
    const std::set<int> hexIds(h.begin(), h.end());
    for (int v : r.mesh.tets[t])
    {
      EXPECT_TRUE(hexIds.count(v));
    }
  }
}

std::vector<int> identity(int size)
{
  std::vector<int> p(static_cast<std::size_t>(size));
  std::iota(p.begin(), p.end(), 0);
  return p;
}

} // namespace

TEST(Tetrahedralizer, UnitCubeHexAndVoxel)
{
  for (bool voxel : { false, true })
  {
    const Grid g = hexGrid(1, identity(8), false, voxel);
    const TetrahedralizeResult r = tetrahedralizeCells(g.points, g.cells.arrays());
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.mesh.tets.size(), 6u);
    EXPECT_EQ(r.invertedCells, 0u) << "voxel " << voxel;
    const MeshCheck c = checkMesh(r.mesh);
    EXPECT_NEAR(c.volume, 1.0, 1e-12);
    EXPECT_EQ(c.boundaryFaces, 12u);
  }
}

// Finite-element output: a quadratic hexahedron (20 nodes) and, on top of it, a quadratic
// tetra (10 nodes) and a Lagrange wedge (18 nodes) are meshed through their corners; their
// mid-edge and face nodes stay unused points.
TEST(Tetrahedralizer, HigherOrderCellsAreMeshedThroughTheirCorners)
{
  std::vector<Vec3> points;
  auto add = [&](double x, double y, double z)
  {
    points.emplace_back(x, y, z);
    return static_cast<std::int64_t>(points.size() - 1);
  };
  const std::vector<std::int64_t> cube{ add(0, 0, 0), add(1, 0, 0), add(1, 1, 0), add(0, 1, 0),
    add(0, 0, 1), add(1, 0, 1), add(1, 1, 1), add(0, 1, 1) };
  const std::int64_t apex = add(0, 0, 2), wedgeTop0 = add(1, 0, 2), wedgeTop1 = add(1, 1, 2);
  CellList cells;
  std::vector<std::int64_t> hex20(cube);
  for (int k = 0; k < 12; ++k)
  {
    hex20.push_back(add(0.5, 0.5, 0.5)); // stands for the mid-edge nodes: never used
  }
  cells.add(25, hex20);
  std::vector<std::int64_t> tet10{ cube[4], cube[5], cube[7], apex };
  for (int k = 0; k < 6; ++k)
  {
    tet10.push_back(add(0.2, 0.2, 1.2));
  }
  cells.add(24, tet10);
  std::vector<std::int64_t> wedge18{ cube[5], cube[7], cube[6], wedgeTop0, apex, wedgeTop1 };
  // (wedge corners: triangle (5, 7, 6) at z = 1 below triangle (top0, apex, top1) at z = 2)
  for (int k = 0; k < 12; ++k)
  {
    wedge18.push_back(add(0.8, 0.6, 1.5));
  }
  cells.add(73, wedge18);

  const TetrahedralizeResult r = tetrahedralizeCells(points, cells.arrays());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.linearisedCells, 3u);
  EXPECT_EQ(r.unsupportedCells, 0u);
  EXPECT_EQ(r.invertedCells, 0u);
  EXPECT_NE(r.message.find("corner points"), std::string::npos) << r.message;
  const MeshCheck c = checkMesh(r.mesh);
  // The cube, the tet (1/6) and the wedge over the other half of the top face (1/2).
  EXPECT_NEAR(c.volume, 1.0 + 1.0 / 6.0 + 0.5, 1e-12);
  for (const auto& t : r.mesh.tets)
  {
    for (int v : t)
    {
      EXPECT_TRUE(v < 11) << "a tet uses a mid-node (point " << v << ")";
    }
  }
}

// Polyhedral meshes (Fluent, STAR-CCM+ exports): a cube given as a polyhedron whose faces come
// in mixed orientations, next to a hexahedron sharing its face x = 1, and a pentagonal prism
// given with every face inward; a face stream that runs out is reported as malformed.
TEST(Tetrahedralizer, PolyhedraAreSplitThroughTheirFaces)
{
  std::vector<Vec3> points;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        points.emplace_back(i, j, k);
  auto id = [](int i, int j, int k) { return static_cast<std::int64_t>(i + 3 * (j + 2 * k)); };
  CellList cells;
  std::vector<std::int64_t> stream, locations;
  auto addPolyhedron = [&](const std::vector<std::vector<std::int64_t>>& faces)
  { ::addPolyhedron(cells, stream, locations, faces); };
  // Cube [0,1]^3: bottom outward, top inward, sides mixed.
  addPolyhedron({ { id(0, 0, 0), id(0, 1, 0), id(1, 1, 0), id(1, 0, 0) },
    { id(0, 0, 1), id(0, 1, 1), id(1, 1, 1), id(1, 0, 1) },
    { id(0, 0, 0), id(1, 0, 0), id(1, 0, 1), id(0, 0, 1) },
    { id(0, 1, 0), id(1, 1, 0), id(1, 1, 1), id(0, 1, 1) },
    { id(0, 0, 0), id(0, 0, 1), id(0, 1, 1), id(0, 1, 0) },
    { id(1, 0, 0), id(1, 0, 1), id(1, 1, 1), id(1, 1, 0) } });
  // Cube [1,2] x [0,1]^2 as a VTK hexahedron.
  locations.push_back(-1);
  cells.add(kVtkHexahedron,
    { id(1, 0, 0), id(2, 0, 0), id(2, 1, 0), id(1, 1, 0), id(1, 0, 1), id(2, 0, 1), id(2, 1, 1),
      id(1, 1, 1) });
  // Pentagonal prism over z in [2, 3] (its own points), every face inward.
  const std::int64_t base = static_cast<std::int64_t>(points.size());
  for (int level = 0; level < 2; ++level)
  {
    for (int k = 0; k < 5; ++k)
    {
      const double a = 2.0 * M_PI * k / 5.0;
      points.emplace_back(std::cos(a), std::sin(a), 2.0 + level);
    }
  }
  std::vector<std::vector<std::int64_t>> prism{ { base + 0, base + 1, base + 2, base + 3,
                                                  base + 4 },
    { base + 9, base + 8, base + 7, base + 6, base + 5 } };
  for (int k = 0; k < 5; ++k)
  {
    const std::int64_t a = base + k, b = base + (k + 1) % 5;
    prism.push_back({ a, a + 5, b + 5, b });
  }
  addPolyhedron(prism);
  CellArrays arrays = withFaces(cells, stream, locations);
  const TetrahedralizeResult r = tetrahedralizeCells(points, arrays);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.unsupportedCells, 0u);
  EXPECT_EQ(r.badCells, 0u);
  EXPECT_EQ(r.invertedCells, 0u) << "inward faces of a polyhedron do not make it inverted";
  const MeshCheck c = checkMesh(r.mesh); // conforming across the shared face x = 1
  const double pentagon = 2.5 * std::sin(2.0 * M_PI / 5.0);
  EXPECT_NEAR(c.volume, 2.0 + pentagon, 1e-12);
  EXPECT_EQ(c.boundaryFaces, 20u + 2u * 3u + 5u * 2u); // two cubes' outside, the prism's

  // A polyhedron whose stream claims more faces than it has is malformed input.
  locations.push_back(static_cast<std::int64_t>(stream.size()));
  stream.insert(stream.end(), { 9, 3, id(0, 0, 0), id(1, 0, 0), id(0, 1, 0) });
  cells.add(kVtkPolyhedron, { id(0, 0, 0), id(1, 0, 0), id(0, 1, 0) });
  arrays = withFaces(cells, stream, locations);
  const TetrahedralizeResult bad = tetrahedralizeCells(points, arrays);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("polyhedron 3 has a malformed face list"), std::string::npos)
    << bad.message;
}

TEST(Tetrahedralizer, HexGridConformsForAnyLabelling)
{
  const int n = 3;
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 6; ++trial)
  {
    std::vector<int> perm = identity((n + 1) * (n + 1) * (n + 1));
    if (trial == 1)
    {
      std::reverse(perm.begin(), perm.end());
    }
    else if (trial > 1)
    {
      std::shuffle(perm.begin(), perm.end(), rng);
    }
    for (bool mirrored : { false, true })
    {
      SCOPED_TRACE("trial " + std::to_string(trial) + (mirrored ? " mirrored" : ""));
      checkGrid(hexGrid(n, perm, mirrored, false), n, mirrored);
      checkGrid(hexGrid(n, perm, mirrored, true), n, mirrored);
    }
  }
}

TEST(Tetrahedralizer, MixedMeshIsConforming)
{
  // [0,3]x[0,1]x[0,1]: a hexahedron, a cube cut into two wedges, and a cube cut into
  // pyramids around its centre, two of which are given as tetrahedra pairs.
  std::vector<Vec3> points;
  const auto grid = [](int i, int j, int k)
  { return static_cast<std::int64_t>(i + 4 * (j + 2 * k)); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        points.emplace_back(i, j, k);
  const std::int64_t centre = static_cast<std::int64_t>(points.size());
  points.emplace_back(2.5, 0.5, 0.5);
  CellList cells;
  cells.add(kVtkHexahedron,
    { grid(0, 0, 0), grid(1, 0, 0), grid(1, 1, 0), grid(0, 1, 0), grid(0, 0, 1), grid(1, 0, 1),
      grid(1, 1, 1), grid(0, 1, 1) });
  // Wedges: base triangle normal pointing away from the top (VTK), i.e. clockwise seen from +z.
  cells.add(kVtkWedge,
    { grid(1, 0, 0), grid(2, 1, 0), grid(2, 0, 0), grid(1, 0, 1), grid(2, 1, 1), grid(2, 0, 1) });
  cells.add(kVtkWedge,
    { grid(1, 0, 0), grid(1, 1, 0), grid(2, 1, 0), grid(1, 0, 1), grid(1, 1, 1), grid(2, 1, 1) });
  // Pyramids: base normal towards the apex (the centre).
  cells.add(
    kVtkPyramid, { grid(2, 0, 0), grid(2, 1, 0), grid(2, 1, 1), grid(2, 0, 1), centre }); // x = 2
  cells.add(
    kVtkPyramid, { grid(3, 0, 0), grid(3, 0, 1), grid(3, 1, 1), grid(3, 1, 0), centre }); // x = 3
  cells.add(
    kVtkPyramid, { grid(2, 0, 0), grid(3, 0, 0), grid(3, 1, 0), grid(2, 1, 0), centre }); // z = 0
  cells.add(
    kVtkPyramid, { grid(2, 0, 1), grid(2, 1, 1), grid(3, 1, 1), grid(3, 0, 1), centre }); // z = 1
  // y = 0 and y = 1 pyramids as two tets each (any diagonal: those faces are boundary).
  cells.add(kVtkTetra, { grid(3, 0, 0), grid(2, 0, 0), grid(3, 0, 1), centre });
  cells.add(kVtkTetra, { grid(3, 0, 1), grid(2, 0, 0), grid(2, 0, 1), centre });
  cells.add(kVtkTetra, { grid(3, 1, 1), grid(2, 1, 0), grid(3, 1, 0), centre });
  cells.add(kVtkTetra, { grid(2, 1, 1), grid(2, 1, 0), grid(3, 1, 1), centre });
  // 2D and 1D cells are skipped, polyhedra reported as unsupported.
  cells.add(9, { grid(0, 0, 0), grid(1, 0, 0), grid(1, 1, 0), grid(0, 1, 0) });
  cells.add(5, { grid(0, 0, 0), grid(1, 0, 0), grid(1, 1, 0) });
  cells.add(3, { grid(0, 0, 0), grid(1, 0, 0) });
  cells.add(42, std::vector<std::int64_t>(8, 0));

  const TetrahedralizeResult r = tetrahedralizeCells(points, cells.arrays());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.skippedCells, 3u);
  EXPECT_EQ(r.unsupportedCells, 1u);
  EXPECT_EQ(r.invertedCells, 0u);
  EXPECT_EQ(r.steinerPoints, 0u);
  EXPECT_EQ(r.mesh.tets.size(), 6u + 3u + 3u + 4u * 2u + 4u);
  const MeshCheck c = checkMesh(r.mesh);
  EXPECT_NEAR(c.volume, 3.0, 1e-12);
  EXPECT_EQ(c.boundaryFaces, 28u);
  EXPECT_FALSE(r.message.empty());
}

TEST(Tetrahedralizer, TwistedHexGetsCentroid)
{
  // Top face rotated 60 degrees: not star-shaped from its smallest vertex.
  std::vector<Vec3> points;
  const double angle = M_PI / 3.0;
  const std::array<Vec3, 4> base{ { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) } };
  for (const Vec3& p : base)
  {
    points.push_back(p);
  }
  for (const Vec3& p : base)
  {
    const Vec3 d = p - Vec3(0.5, 0.5, 0);
    points.emplace_back(0.5 + std::cos(angle) * d.x() - std::sin(angle) * d.y(),
      0.5 + std::sin(angle) * d.x() + std::cos(angle) * d.y(), 1.0);
  }
  CellList cells;
  cells.add(kVtkHexahedron, { 0, 1, 2, 3, 4, 5, 6, 7 });
  const TetrahedralizeResult r = tetrahedralizeCells(points, cells.arrays());
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.steinerPoints, 1u);
  ASSERT_EQ(r.mesh.points.size(), 9u);
  ASSERT_EQ(r.steinerPointCells.size(), 1u);
  EXPECT_EQ(r.steinerPointCells[0], 0);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : points)
  {
    centroid += p / 8.0;
  }
  EXPECT_NEAR((r.mesh.points[8] - centroid).norm(), 0.0, 1e-15);
  EXPECT_EQ(r.mesh.tets.size(), 12u);
  const MeshCheck c = checkMesh(r.mesh);
  EXPECT_EQ(c.boundaryFaces, 12u);
  const std::set<Tri> faces = allTetFaces(r.mesh);
  for (const auto& q : kHexQuads)
  {
    expectQuadFollowsRule(faces, q);
  }
}

TEST(Tetrahedralizer, BadInputIsReported)
{
  const std::vector<Vec3> points{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  CellList cells;
  cells.add(kVtkTetra, { 0, 1, 2, 7 });
  cells.add(kVtkTetra, { 0, 1, 2 });
  cells.add(kVtkTetra, { 0, 2, 1, 3 }); // inverted
  cells.add(kVtkTetra, { 0, 1, 1, 3 }); // collapsed
  const TetrahedralizeResult r = tetrahedralizeCells(points, cells.arrays());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.mesh.tets.size(), 1u);
  EXPECT_EQ(r.parentCell[0], 2);
  EXPECT_EQ(r.invertedCells, 1u);
  EXPECT_EQ(r.degenerateCells, 1u);
  EXPECT_GT(signedVolume(r.mesh, 0), 0.0);
}

TEST(Tetrahedralizer, PrismsFollowTheRule)
{
  for (unsigned char type : { kVtkPentagonalPrism, kVtkHexagonalPrism })
  {
    const int n = type == kVtkPentagonalPrism ? 5 : 6;
    std::vector<Vec3> points;
    for (int layer = 0; layer < 2; ++layer)
      for (int i = 0; i < n; ++i)
      {
        const double a = 2.0 * M_PI * i / n;
        points.emplace_back(std::cos(a), std::sin(a), layer);
      }
    std::vector<std::int64_t> ids(static_cast<std::size_t>(2 * n));
    std::iota(ids.begin(), ids.end(), 0);
    std::rotate(ids.begin(), ids.begin() + 2, ids.begin() + n); // smallest id not first
    std::rotate(ids.begin() + n, ids.begin() + n + 2, ids.end());
    CellList cells;
    cells.add(type, ids);
    const TetrahedralizeResult r = tetrahedralizeCells(points, cells.arrays());
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.mesh.tets.size(), static_cast<std::size_t>(expectedTetCount(type)));
    const MeshCheck c = checkMesh(r.mesh);
    EXPECT_NEAR(c.volume, 0.5 * n * std::sin(2.0 * M_PI / n), 1e-12);
    EXPECT_EQ(c.boundaryFaces, static_cast<std::size_t>(2 * (n - 2) + 2 * n));
  }
}

// A parallel solver's ghost layer: cells the caller flags as another piece's make no tets.
TEST(Tetrahedralizer, CellsOfOtherPiecesAreSkippedAndCounted)
{
  const std::vector<Vec3> points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
    Vec3(1, 1, 1) };
  CellList cells;
  cells.add(10, { 0, 1, 2, 3 }); // VTK_TETRA
  cells.add(10, { 1, 2, 3, 4 });
  cells.add(10, { 1, 2, 3, 4 }); // the ghost copy of the second one
  const std::vector<unsigned char> otherPieces = { 0, 0, 1 };
  CellArrays arrays = cells.arrays();
  arrays.otherPieces = otherPieces.data();
  const TetrahedralizeResult r = tetrahedralizeCells(points, arrays);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.mesh.tets.size(), 2u);
  EXPECT_EQ(r.otherPiecesCells, 1u);
  EXPECT_EQ(r.parentCell, (std::vector<std::int64_t>{ 0, 1 }));
  EXPECT_NE(r.message.find("1 ghost cells skipped"), std::string::npos) << r.message;
}

// OpenFOAM's refinement interface: a coarse cell [0,1]^3 next to four cells of half its size,
// written as a polyhedron whose side x = 1 is the four small cells' faces and whose four other
// sides carry the hanging node on their x = 1 edge. The points on x = 1 come first, so the
// smallest id is in the plane of faces it is not on, and a side's fan from its smallest id
// ran along the collinear run (1,0,0)-(1,0,0.5)-(1,0,1). Both left a crack along x = 1.
TEST(Tetrahedralizer, ARefinementInterfacePolyhedronConformsToItsSmallNeighbours)
{
  std::vector<Vec3> points;
  std::map<std::array<int, 3>, std::int64_t> idOf; // in halves: (2x, 2y, 2z)
  auto add = [&](int i, int j, int k)
  {
    idOf[{ i, j, k }] = static_cast<std::int64_t>(points.size());
    points.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);
  };
  for (int i : { 2, 3, 0 })
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        if (i != 0 || (j != 1 && k != 1))
          add(i, j, k);
  auto id = [&](int i, int j, int k) { return idOf.at({ i, j, k }); };
  CellList cells;
  std::vector<std::int64_t> stream, locations;
  for (int j = 0; j < 2; ++j)
  {
    for (int k = 0; k < 2; ++k)
    {
      locations.push_back(-1);
      cells.add(kVtkHexahedron,
        { id(2, j, k), id(3, j, k), id(3, j + 1, k), id(2, j + 1, k), id(2, j, k + 1),
          id(3, j, k + 1), id(3, j + 1, k + 1), id(2, j + 1, k + 1) });
    }
  }
  const std::vector<std::vector<std::int64_t>> faces = { { id(0, 0, 0), id(0, 0, 2), id(0, 2, 2),
                                                           id(0, 2, 0) },  // x = 0
    { id(2, 0, 0), id(2, 1, 0), id(2, 1, 1), id(2, 0, 1) },                // x = 1
    { id(2, 1, 0), id(2, 2, 0), id(2, 2, 1), id(2, 1, 1) },                //
    { id(2, 0, 1), id(2, 1, 1), id(2, 1, 2), id(2, 0, 2) },                //
    { id(2, 1, 1), id(2, 2, 1), id(2, 2, 2), id(2, 1, 2) },                //
    { id(0, 0, 0), id(2, 0, 0), id(2, 0, 1), id(2, 0, 2), id(0, 0, 2) },   // y = 0
    { id(0, 2, 0), id(0, 2, 2), id(2, 2, 2), id(2, 2, 1), id(2, 2, 0) },   // y = 1
    { id(0, 0, 0), id(0, 2, 0), id(2, 2, 0), id(2, 1, 0), id(2, 0, 0) },   // z = 0
    { id(0, 0, 2), id(2, 0, 2), id(2, 1, 2), id(2, 2, 2), id(0, 2, 2) } }; // z = 1
  addPolyhedron(cells, stream, locations, faces);
  CellArrays arrays = withFaces(cells, stream, locations);
  const TetrahedralizeResult r = tetrahedralizeCells(points, arrays);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.degenerateTets, 0u) << r.message;
  const MeshCheck c = checkMesh(r.mesh);
  EXPECT_NEAR(c.volume, 1.5, 1e-12);
  // The box [0, 1.5] x [0, 1]^2 only: x = 0 (2), the coarse sides (4 x 3), the small cells'
  // x = 1.5 side (8) and their other outer sides (4 x 4). A crack adds faces on x = 1.
  EXPECT_EQ(c.boundaryFaces, 2u + 12u + 8u + 16u);
}
