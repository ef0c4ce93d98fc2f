#include "mesh/BoundarySurface.h"

namespace metricalign
{

std::vector<BoundaryFace> extractBoundaryFaceSides(
  const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours)
{
  std::vector<BoundaryFace> faces;
  for (std::size_t t = 0; t < mesh.tets.size() && t < neighbours.size(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (neighbours[t][static_cast<std::size_t>(i)] < 0)
      {
        faces.push_back(BoundaryFace{ tetFace(mesh.tets[t], i), static_cast<int>(t), i });
      }
    }
  }
  return faces;
}

std::vector<std::array<int, 3>> extractBoundaryFaces(
  const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours)
{
  std::vector<std::array<int, 3>> triangles;
  for (const BoundaryFace& face : extractBoundaryFaceSides(mesh, neighbours))
  {
    triangles.push_back(face.vertices);
  }
  return triangles;
}

} // namespace metricalign
