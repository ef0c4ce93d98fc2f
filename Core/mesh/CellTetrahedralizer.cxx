#include "mesh/CellTetrahedralizer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

namespace metricalign
{

namespace
{

/// A polygonal face, as local or global vertex ids, outward for a positive cell.
/// Most vertices of one face (a polyhedron's faces may be large polygons).
constexpr int kMaxFaceVertices = 32;

struct Polygon
{
  int size = 0;
  std::array<int, kMaxFaceVertices> v{};
};

/// Topological dimension of a VTK cell type, -1 when unknown (values from vtkCellType.h).
int cellDimension(unsigned char type)
{
  switch (type)
  {
    case 0: // empty cell
    case 1: // vertex
    case 2: // poly-vertex
      return 0;
    case 3:
    case 4:
    case 21:
    case 35:
    case 51:
    case 60:
    case 68:
    case 75:
      return 1;
    case 5:
    case 6:
    case 7:
    case 8:
    case 9:
    case 22:
    case 23:
    case 28:
    case 30:
    case 34:
    case 36:
    case 52:
    case 53:
    case 54:
    case 61:
    case 62:
    case 63:
    case 69:
    case 70:
    case 76:
    case 77:
      return 2;
    case 10:
    case 11:
    case 12:
    case 13:
    case 14:
    case 15:
    case 16:
    case 24:
    case 25:
    case 26:
    case 27:
    case 29:
    case 31:
    case 32:
    case 33:
    case 37:
    case 41:
    case 42:
    case 55:
    case 56:
    case 64:
    case 65:
    case 66:
    case 67:
    case 71:
    case 72:
    case 73:
    case 74:
    case 78:
    case 79:
    case 80:
    case 81:
      return 3;
    default:
      return -1;
  }
}

/// Number of vertices of a supported linear cell, 0 when not supported.
int linearCellSize(unsigned char type)
{
  switch (type)
  {
    case kVtkTetra:
      return 4;
    case kVtkVoxel:
      return 8;
    case kVtkHexahedron:
      return 8;
    case kVtkWedge:
      return 6;
    case kVtkPyramid:
      return 5;
    case kVtkPentagonalPrism:
      return 10;
    case kVtkHexagonalPrism:
      return 12;
    default:
      return 0;
  }
}

/// The linear cell made by the corner points of a higher-order 3D cell (quadratic, Lagrange,
/// Bezier: VTK lists the corners first, in the linear cell's order); 0 when not one.
unsigned char linearCornerCell(unsigned char type)
{
  switch (type)
  {
    case 24: // quadratic tetra
    case 71: // Lagrange tetrahedron
    case 78: // Bezier tetrahedron
      return kVtkTetra;
    case 25: // quadratic hexahedron
    case 29: // triquadratic hexahedron
    case 33: // biquadratic-quadratic hexahedron
    case 72: // Lagrange hexahedron
    case 79: // Bezier hexahedron
      return kVtkHexahedron;
    case 26: // quadratic wedge
    case 31: // quadratic-linear wedge
    case 32: // biquadratic-quadratic wedge
    case 73: // Lagrange wedge
    case 80: // Bezier wedge
      return kVtkWedge;
    case 27: // quadratic pyramid
    case 37: // triquadratic pyramid
    case 74: // Lagrange pyramid
    case 81: // Bezier pyramid
      return kVtkPyramid;
    default:
      return 0;
  }
}

Polygon polygon(std::initializer_list<int> ids)
{
  Polygon p;
  for (int id : ids)
  {
    p.v[static_cast<std::size_t>(p.size++)] = id;
  }
  return p;
}

/// Outward faces (local ids) of a positive cell. Voxels are reordered to hexahedra first.
std::vector<Polygon> localFaces(unsigned char type)
{
  switch (type)
  {
    case kVtkTetra:
      return { polygon({ 1, 2, 3 }), polygon({ 0, 3, 2 }), polygon({ 0, 1, 3 }),
        polygon({ 0, 2, 1 }) };
    case kVtkWedge:
      return { polygon({ 0, 1, 2 }), polygon({ 3, 5, 4 }), polygon({ 0, 3, 4, 1 }),
        polygon({ 1, 4, 5, 2 }), polygon({ 2, 5, 3, 0 }) };
    case kVtkPyramid:
      return { polygon({ 0, 3, 2, 1 }), polygon({ 0, 1, 4 }), polygon({ 1, 2, 4 }),
        polygon({ 2, 3, 4 }), polygon({ 3, 0, 4 }) };
    default:
      break;
  }
  // Hexahedron and n-gonal prisms: base 0..n-1 (normal towards the top), top n..2n-1.
  const int n = type == kVtkPentagonalPrism ? 5 : (type == kVtkHexagonalPrism ? 6 : 4);
  std::vector<Polygon> faces;
  Polygon base;
  Polygon top;
  base.size = top.size = n;
  for (int i = 0; i < n; ++i)
  {
    base.v[static_cast<std::size_t>(i)] = (n - i) % n;
    top.v[static_cast<std::size_t>(i)] = n + i;
  }
  faces.push_back(base);
  faces.push_back(top);
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    faces.push_back(polygon({ i, j, j + n, i + n }));
  }
  return faces;
}

/// Drops repeated consecutive ids (collapsed cells), across the wrap too.
Polygon withoutRepeats(const Polygon& f)
{
  Polygon g;
  for (int k = 0; k < f.size; ++k)
  {
    const int id = f.v[static_cast<std::size_t>(k)];
    if (g.size == 0 || g.v[static_cast<std::size_t>(g.size - 1)] != id)
    {
      g.v[static_cast<std::size_t>(g.size++)] = id;
    }
  }
  while (g.size > 1 && g.v[0] == g.v[static_cast<std::size_t>(g.size - 1)])
  {
    --g.size;
  }
  return g;
}

/// Maps a local face to global ids, dropping repeated consecutive ids (collapsed cells).
Polygon globalFace(const Polygon& local, const std::vector<int>& ids)
{
  Polygon g;
  g.size = local.size;
  for (int k = 0; k < local.size; ++k)
  {
    g.v[static_cast<std::size_t>(k)] =
      ids[static_cast<std::size_t>(local.v[static_cast<std::size_t>(k)])];
  }
  return withoutRepeats(g);
}

/// Reverses faces so that every edge shared by two faces is traversed both ways (one
/// orientation for the whole closed surface), by a walk over the faces from the first. Faces
/// an edge joins to more than one other face keep their order: such a cell then splits badly
/// and is reported as such.
void orientAlike(std::vector<Polygon>& faces)
{
  // Each face's directed edges, keyed by their undirected ends.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edgeFaces;
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
  {
    const Polygon& p = faces[static_cast<std::size_t>(f)];
    for (int k = 0; k < p.size; ++k)
    {
      const int a = p.v[static_cast<std::size_t>(k)];
      const int b = p.v[static_cast<std::size_t>((k + 1) % p.size)];
      edgeFaces[{ std::min(a, b), std::max(a, b) }].push_back({ f, a < b });
    }
  }
  std::vector<char> seen(faces.size(), 0), flipped(faces.size(), 0);
  std::vector<int> queue;
  for (int start = 0; start < static_cast<int>(faces.size()); ++start)
  {
    if (seen[static_cast<std::size_t>(start)])
    {
      continue;
    }
    seen[static_cast<std::size_t>(start)] = 1;
    queue.assign(1, start);
    for (std::size_t q = 0; q < queue.size(); ++q)
    {
      const int f = queue[q];
      const Polygon& p = faces[static_cast<std::size_t>(f)];
      for (int k = 0; k < p.size; ++k)
      {
        const int a = p.v[static_cast<std::size_t>(k)];
        const int b = p.v[static_cast<std::size_t>((k + 1) % p.size)];
        const auto& sharing = edgeFaces[{ std::min(a, b), std::max(a, b) }];
        if (sharing.size() != 2)
        {
          continue;
        }
        // Direction of this edge in f as it will end up (a < b, flipped if f is).
        const bool forward = (a < b) != (flipped[static_cast<std::size_t>(f)] != 0);
        for (const auto& [g, gForward] : sharing)
        {
          if (g == f || seen[static_cast<std::size_t>(g)])
          {
            continue;
          }
          seen[static_cast<std::size_t>(g)] = 1;
          flipped[static_cast<std::size_t>(g)] = gForward == forward ? 1 : 0;
          queue.push_back(g);
        }
      }
    }
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (flipped[f])
    {
      std::reverse(faces[f].v.begin(), faces[f].v.begin() + faces[f].size);
    }
  }
}

bool contains(const Polygon& f, int id)
{
  return std::find(f.v.begin(), f.v.begin() + f.size, id) != f.v.begin() + f.size;
}

/// True when the fan of f from its vertex at index m has a flat triangle (sine of its angle at
/// the fan's vertex below 1e-10).
bool fanHasFlatTriangle(const Polygon& f, int m, const std::vector<Vec3>& points)
{
  const auto at = [&](int k)
  { return points[static_cast<std::size_t>(f.v[static_cast<std::size_t>((m + k) % f.size)])]; };
  const Vec3& a = at(0);
  for (int k = 1; k + 1 < f.size; ++k)
  {
    const Vec3 u = at(k) - a, w = at(k + 1) - a;
    if (!(u.cross(w).norm() > 1e-10 * u.norm() * w.norm()))
    {
      return true;
    }
  }
  return false;
}

/// Index in f of the vertex its fan starts from: the smallest id whose fan has no flat
/// triangle, else the smallest id. The same for every cell sharing the face (it depends on the
/// ids and points only), so the cells conform. A corner at the end of a run of collinear
/// points (a hanging node on a polyhedron's edge, OpenFOAM's refinement interfaces) fanned a
/// zero-area triangle, whose dropped tet left the cell's inner face over it unmatched: a crack.
int fanStart(const Polygon& f, const std::vector<Vec3>& points)
{
  const auto first = f.v.begin();
  int best = static_cast<int>(std::min_element(first, first + f.size) - first);
  if (f.size < 4 || !fanHasFlatTriangle(f, best, points))
  {
    return best;
  }
  std::array<int, kMaxFaceVertices> order{};
  for (int k = 0; k < f.size; ++k)
  {
    order[static_cast<std::size_t>(k)] = k;
  }
  std::sort(order.begin(), order.begin() + f.size,
    [&](int x, int y)
    { return f.v[static_cast<std::size_t>(x)] < f.v[static_cast<std::size_t>(y)]; });
  for (int k = 1; k < f.size; ++k)
  {
    if (!fanHasFlatTriangle(f, order[static_cast<std::size_t>(k)], points))
    {
      return order[static_cast<std::size_t>(k)];
    }
  }
  return best;
}

/// Fans face f (fanStart) and cones every triangle to `apex`; the tet (a, c, b, apex) is
/// positive when (a, b, c) is outward and apex inside.
void coneFace(const Polygon& f, int apex, const std::vector<Vec3>& points,
  std::vector<std::array<int, 4>>& tets)
{
  if (f.size < 3)
  {
    return;
  }
  const int m = fanStart(f, points);
  const auto at = [&](int k) { return f.v[static_cast<std::size_t>((m + k) % f.size)]; };
  for (int k = 1; k + 1 < f.size; ++k)
  {
    tets.push_back({ { at(0), at(k + 1), at(k), apex } });
  }
}

struct SignCount
{
  std::size_t positive = 0;
  std::size_t negative = 0;
  std::size_t zero = 0;
};

bool distinct(const std::array<int, 4>& t)
{
  return t[0] != t[1] && t[0] != t[2] && t[0] != t[3] && t[1] != t[2] && t[1] != t[3] &&
    t[2] != t[3];
}

/// Signed volumes (0 for repeated ids or below the tolerance); `steiner` stands for id -2.
SignCount classify(const std::vector<std::array<int, 4>>& tets, const std::vector<Vec3>& points,
  const Vec3& steiner, double zeroVolume, std::vector<double>& volumes)
{
  SignCount count;
  volumes.assign(tets.size(), 0.0);
  const auto point = [&](int id) -> const Vec3&
  { return id < 0 ? steiner : points[static_cast<std::size_t>(id)]; };
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    const auto& t = tets[k];
    const double v =
      distinct(t) ? tetVolume(point(t[0]), point(t[1]), point(t[2]), point(t[3])) : 0.0;
    if (std::abs(v) <= zeroVolume)
    {
      ++count.zero;
    }
    else
    {
      volumes[k] = v;
      ++(v > 0.0 ? count.positive : count.negative);
    }
  }
  return count;
}

/// Splits one cell (global ids, hexahedron order for voxels) and appends its tets.
class CellSplitter
{
public:
  CellSplitter(const std::vector<Vec3>& points, TetrahedralizeResult& result)
    : points_(points)
    , result_(result)
  {
  }

  void split(unsigned char type, const std::vector<int>& ids, std::int64_t cell)
  {
    faces_.clear();
    for (const Polygon& local :
      facesOf(type == kVtkVoxel ? static_cast<unsigned char>(kVtkHexahedron) : type))
    {
      faces_.push_back(globalFace(local, ids));
    }
    splitFaces(ids, cell);
  }

  /// A polyhedron given by its faces (global ids, any orientation): the faces are oriented
  /// alike across their shared edges, then outward by the sign of the volume they enclose,
  /// then split as any cell.
  void splitPolyhedron(const std::vector<Polygon>& faces, std::int64_t cell)
  {
    faces_.clear();
    std::vector<int> ids;
    for (const Polygon& f : faces)
    {
      faces_.push_back(withoutRepeats(f));
      ids.insert(ids.end(), f.v.begin(), f.v.begin() + f.size);
    }
    orientAlike(faces_);
    // VTK fixes no orientation for a polyhedron's faces: outward is the way its volume is
    // positive, not an inverted cell.
    if (enclosedVolume(faces_) < 0.0)
    {
      for (Polygon& f : faces_)
      {
        std::reverse(f.v.begin(), f.v.begin() + f.size);
      }
    }
    splitFaces(ids, cell);
  }

private:
  /// Signed volume enclosed by the faces (divergence theorem over their fans, about the first
  /// point for accuracy): positive when they face outward.
  double enclosedVolume(const std::vector<Polygon>& faces) const
  {
    if (faces.empty() || faces.front().size == 0)
    {
      return 0.0;
    }
    const Vec3& o = points_[static_cast<std::size_t>(faces.front().v[0])];
    double sixV = 0.0;
    for (const Polygon& f : faces)
    {
      const Vec3 a = points_[static_cast<std::size_t>(f.v[0])] - o;
      for (int k = 1; k + 1 < f.size; ++k)
      {
        const Vec3 b = points_[static_cast<std::size_t>(f.v[static_cast<std::size_t>(k)])] - o;
        const Vec3 c = points_[static_cast<std::size_t>(f.v[static_cast<std::size_t>(k + 1)])] - o;
        sixV += a.dot(b.cross(c));
      }
    }
    return sixV / 6.0;
  }

  void splitFaces(const std::vector<int>& ids, std::int64_t cell)
  {
    const double zeroVolume = zeroVolumeTolerance(ids);
    const int apex = *std::min_element(ids.begin(), ids.end());
    tets_.clear();
    for (const Polygon& f : faces_)
    {
      if (!contains(f, apex))
      {
        coneFace(f, apex, points_, tets_);
      }
    }
    const Vec3 none = Vec3::Zero();
    const SignCount cone = classify(tets_, points_, none, zeroVolume, volumes_);
    if (cone.positive == 0 && cone.negative == 0)
    {
      result_.degenerateTets += cone.zero;
      ++result_.degenerateCells;
      return;
    }
    const bool oneSign = cone.positive == 0 || cone.negative == 0;
    if (oneSign && cone.zero == 0)
    {
      emit(cone, none, cell, false);
      return;
    }
    // Not star-shaped from its smallest vertex: cone every face from the centroid. Also when
    // the vertex is only weakly so, in the plane of faces it is not on (a polyhedron whose
    // side is split into coplanar faces to match finer neighbours): their flat tets would be
    // dropped and the cone would show that side as one fan, not as those faces: a crack.
    const Vec3 centroid = vertexCentroid(ids);
    std::vector<std::array<int, 4>> coneTets;
    coneTets.swap(tets_);
    tets_.clear();
    for (const Polygon& f : faces_)
    {
      coneFace(f, -2, points_, tets_);
    }
    const SignCount star = classify(tets_, points_, centroid, zeroVolume, volumes_);
    if (oneSign && !((star.positive == 0) != (star.negative == 0) && star.zero < cone.zero))
    {
      tets_.swap(coneTets);
      classify(tets_, points_, none, zeroVolume, volumes_);
      emit(cone, none, cell, false);
      return;
    }
    if ((star.positive == 0) != (star.negative == 0))
    {
      emit(star, centroid, cell, true);
      result_.steinerPointCells.push_back(cell);
      return;
    }
    // Hopeless cell (badly twisted): keep what is positive in the vertex cone.
    ++result_.badCells;
    tets_.swap(coneTets);
    const SignCount kept = classify(tets_, points_, none, zeroVolume, volumes_);
    emit(kept, none, cell, false);
  }

private:
  /// localFaces(type), built once per type and splitter (not once per cell).
  const std::vector<Polygon>& facesOf(unsigned char type)
  {
    std::vector<Polygon>& faces = localFaceCache_[type];
    if (faces.empty())
    {
      faces = localFaces(type);
    }
    return faces;
  }

  double zeroVolumeTolerance(const std::vector<int>& ids) const
  {
    Eigen::AlignedBox3d box;
    for (int id : ids)
    {
      box.extend(points_[static_cast<std::size_t>(id)]);
    }
    const double d = box.diagonal().norm();
    return 1e-12 * d * d * d;
  }

  Vec3 vertexCentroid(const std::vector<int>& ids) const
  {
    std::vector<int> unique(ids);
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    Vec3 c = Vec3::Zero();
    for (int id : unique)
    {
      c += points_[static_cast<std::size_t>(id)];
    }
    return c / static_cast<double>(unique.size());
  }

  /// Appends tets of the majority sign (flipped when negative); others count as degenerate.
  void emit(const SignCount& count, const Vec3& steiner, std::int64_t cell, bool withSteiner)
  {
    const bool inverted = count.positive == 0;
    if (inverted)
    {
      ++result_.invertedCells;
    }
    int steinerId = -1;
    if (withSteiner)
    {
      steinerId = static_cast<int>(result_.mesh.points.size());
      result_.mesh.points.push_back(steiner);
      ++result_.steinerPoints;
    }
    for (std::size_t k = 0; k < tets_.size(); ++k)
    {
      const bool keep = inverted ? volumes_[k] < 0.0 : volumes_[k] > 0.0;
      if (!keep)
      {
        ++result_.degenerateTets;
        continue;
      }
      std::array<int, 4> t = tets_[k];
      for (int& id : t)
      {
        id = id < 0 ? steinerId : id;
      }
      if (inverted)
      {
        std::swap(t[1], t[2]);
      }
      result_.mesh.tets.push_back(t);
      result_.parentCell.push_back(cell);
    }
  }

  const std::vector<Vec3>& points_;
  TetrahedralizeResult& result_;
  std::array<std::vector<Polygon>, 256> localFaceCache_;
  std::vector<Polygon> faces_;
  std::vector<std::array<int, 4>> tets_;
  std::vector<double> volumes_;
};

/// The faces of polyhedron c from the face stream; false when the stream is malformed (out of
/// range, a face of fewer than 3 or more than kMaxFaceVertices points, fewer than 4 faces).
bool polyhedronFaces(
  const CellArrays& cells, std::size_t c, std::size_t numPoints, std::vector<Polygon>& faces)
{
  faces.clear();
  const std::int64_t location = cells.faceLocations[c];
  const auto size = static_cast<std::int64_t>(cells.faceStreamSize);
  if (location < 0 || location >= size)
  {
    return false;
  }
  std::int64_t at = location;
  const std::int64_t count = cells.faceStream[at++];
  if (count < 4)
  {
    return false;
  }
  for (std::int64_t f = 0; f < count; ++f)
  {
    if (at >= size)
    {
      return false;
    }
    const std::int64_t n = cells.faceStream[at++];
    if (n < 3 || n > kMaxFaceVertices || at + n > size)
    {
      return false;
    }
    Polygon p;
    for (std::int64_t k = 0; k < n; ++k)
    {
      const std::int64_t id = cells.faceStream[at++];
      if (id < 0 || id >= static_cast<std::int64_t>(numPoints))
      {
        return false;
      }
      p.v[static_cast<std::size_t>(p.size++)] = static_cast<int>(id);
    }
    faces.push_back(p);
  }
  return true;
}

void appendCount(std::ostringstream& out, std::size_t n, const char* what)
{
  if (n > 0)
  {
    out << (out.tellp() > 0 ? "; " : "") << n << ' ' << what;
  }
}

} // namespace

int expectedTetCount(unsigned char vtkType)
{
  switch (vtkType)
  {
    case kVtkTetra:
      return 1;
    case kVtkPyramid:
      return 2;
    case kVtkWedge:
      return 3;
    case kVtkVoxel:
    case kVtkHexahedron:
      return 6;
    case kVtkPentagonalPrism:
      return 9;
    case kVtkHexagonalPrism:
      return 12;
    default:
      return 0;
  }
}

TetrahedralizeResult tetrahedralizeCells(const std::vector<Vec3>& points, const CellArrays& cells)
{
  TetrahedralizeResult result;
  result.numInputPoints = points.size();
  result.mesh.points = points;
  std::ostringstream errors;
  std::size_t malformed = 0;
  if (cells.numCells > 0 && (!cells.offsets || !cells.connectivity || !cells.types))
  {
    result.ok = false;
    result.message = "null cell arrays";
    return result;
  }
  std::size_t expectedTets = 0;
  for (std::size_t c = 0; c < cells.numCells; ++c)
  {
    expectedTets += static_cast<std::size_t>(expectedTetCount(cells.types[c]));
  }
  result.mesh.tets.reserve(expectedTets);
  result.parentCell.reserve(expectedTets);
  CellSplitter splitter(points, result);
  std::vector<int> ids;
  std::vector<Polygon> polyFaces;
  static constexpr std::array<int, 8> kHexFromVoxel{ { 0, 1, 3, 2, 4, 5, 7, 6 } };
  for (std::size_t c = 0; c < cells.numCells; ++c)
  {
    if (cells.otherPieces && cells.otherPieces[c] != 0)
    {
      ++result.otherPiecesCells;
      continue;
    }
    unsigned char type = cells.types[c];
    const int dim = cellDimension(type);
    if (dim >= 0 && dim < 3)
    {
      ++result.skippedCells;
      continue;
    }
    if (type == kVtkPolyhedron && cells.faceStream && cells.faceLocations)
    {
      if (!polyhedronFaces(cells, c, points.size(), polyFaces))
      {
        if (malformed++ == 0)
        {
          errors << "polyhedron " << c << " has a malformed face list";
        }
        continue;
      }
      splitter.splitPolyhedron(polyFaces, static_cast<std::int64_t>(c));
      continue;
    }
    // A higher-order cell is meshed through its corners (its other nodes stay unused points).
    const unsigned char corners = linearCornerCell(type);
    if (corners != 0)
    {
      type = corners;
      ++result.linearisedCells;
    }
    const int size = linearCellSize(type);
    if (size == 0)
    {
      ++result.unsupportedCells;
      continue;
    }
    const std::int64_t begin = cells.offsets[c];
    const std::int64_t end = cells.offsets[c + 1];
    bool valid = (corners != 0 ? end - begin > size : end - begin == size) && begin >= 0;
    ids.resize(static_cast<std::size_t>(size));
    for (int k = 0; valid && k < size; ++k)
    {
      const std::int64_t id = cells.connectivity[begin + k];
      valid = id >= 0 && id < static_cast<std::int64_t>(points.size());
      ids[static_cast<std::size_t>(k)] = static_cast<int>(id);
    }
    if (!valid)
    {
      if (malformed++ == 0)
      {
        errors << "cell " << c << " has a wrong point count or a point id out of range";
      }
      continue;
    }
    if (type == kVtkVoxel)
    {
      const std::vector<int> voxel(ids);
      for (std::size_t k = 0; k < 8; ++k)
      {
        ids[k] = voxel[static_cast<std::size_t>(kHexFromVoxel[k])];
      }
    }
    splitter.split(type, ids, static_cast<std::int64_t>(c));
  }
  std::ostringstream summary;
  appendCount(summary, malformed, "malformed cells ignored");
  appendCount(summary, result.skippedCells, "non-3D cells skipped");
  appendCount(summary, result.otherPiecesCells,
    "ghost cells skipped (cells another piece owns: meshed twice they would overlap)");
  appendCount(summary, result.unsupportedCells, "unsupported 3D cells ignored");
  appendCount(summary, result.linearisedCells,
    "higher-order cells meshed through their corner points (curved edges and faces taken "
    "straight)");
  appendCount(summary, result.invertedCells, "inverted cells re-oriented");
  appendCount(summary, result.steinerPoints,
    "cells split with a centroid point (non-convex, or not strictly star-shaped from a vertex)");
  appendCount(summary, result.badCells, "badly twisted cells (partly dropped)");
  appendCount(summary, result.degenerateCells, "flat or collapsed cells without volume");
  appendCount(summary, result.degenerateTets, "degenerate tets dropped");
  if (malformed > 0)
  {
    result.ok = false;
    summary << " (first: " << errors.str() << ")";
  }
  result.message = summary.str();
  return result;
}

} // namespace metricalign
