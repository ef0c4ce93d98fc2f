#include "vtkMetricAlignedMesher.h"

#include "MetricAlignArrayNames.h"
#include "MetricAlignFieldTransfer.h"
#include "MetricAlignGatherPieces.h"
#include "MetricAlignMergeBlocks.h"
#include "MetricAlignVTKConversion.h"
#include "MetricQualityArrays.h"
#include "adapt/MeshAdapter.h"
#include "mesh/BackgroundMesh.h"
#include "mesh/CoincidentPoints.h"
#include "mesh/HangingNodes.h"
#include "metric/MetricGradation.h"
#include "metric/MetricInterpolation.h"
#include "quality/MeshQuality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include <vtksys/SystemInformation.hxx>

#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMetricAlignedMesher);

namespace
{
using namespace metricalign;

/// Share of the progress bar given to the metric gradation, when it runs.
constexpr double kGradationShare = 0.05;

/// Metrics for points the tetrahedralisation added (hex centroids): the log-Euclidean mean of
/// the metrics of their neighbours in the tets that contain them.
void completeSteinerMetrics(const TetMesh& mesh, std::vector<Metric>& metrics)
{
  const std::size_t original = metrics.size();
  if (mesh.points.size() == original)
  {
    return;
  }
  std::vector<std::vector<Metric>> neighbours(mesh.points.size() - original);
  for (const auto& tet : mesh.tets)
  {
    for (int a = 0; a < 4; ++a)
    {
      if (static_cast<std::size_t>(tet[a]) < original)
      {
        continue;
      }
      for (int b = 0; b < 4; ++b)
      {
        if (static_cast<std::size_t>(tet[b]) < original)
        {
          neighbours[tet[a] - original].push_back(metrics[tet[b]]);
        }
      }
    }
  }
  for (const auto& around : neighbours)
  {
    const std::vector<double> weights(around.size(), 1.0);
    metrics.push_back(around.empty()
        ? Metric()
        : interpolateLogEuclidean(around.data(), weights.data(), static_cast<int>(around.size())));
  }
}

/// Boundary-region ids given on the input's 2D cells (triangles, and quads split along the
/// diagonal through their smallest point id, as the tetrahedralisation splits them).
void collectTaggedFaces(vtkUnstructuredGrid* input, const char* arrayName,
  const std::vector<int>& canonical, std::vector<std::array<int, 3>>& faces, std::vector<int>& tags)
{
  vtkDataArray* ids = arrayName ? input->GetCellData()->GetArray(arrayName) : nullptr;
  if (!ids)
  {
    return;
  }
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD)
    {
      continue;
    }
    const vtkIdType* raw = nullptr;
    vtkIdType n = 0;
    std::array<int, 4> p{};
    input->GetCellPoints(c, n, raw);
    for (vtkIdType k = 0; k < n && k < 4; ++k)
    {
      p[k] = canonical[static_cast<std::size_t>(raw[k])];
    }
    const int tag = static_cast<int>(ids->GetComponent(c, 0));
    if (type == VTK_TRIANGLE)
    {
      faces.push_back({ p[0], p[1], p[2] });
      tags.push_back(tag);
      continue;
    }
    int first = 0;
    for (int k = 1; k < 4; ++k)
    {
      first = p[k] < p[first] ? k : first;
    }
    const int a = p[first], b = p[(first + 1) % 4], d = p[(first + 2) % 4], e = p[(first + 3) % 4];
    faces.push_back({ a, b, d });
    faces.push_back({ a, d, e });
    tags.push_back(tag);
    tags.push_back(tag);
  }
}

vtkSmartPointer<vtkPolyData> toVTKBoundary(const AdaptResult& result)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // Surface point ids in order of first use (-1: not on the boundary yet).
  std::vector<vtkIdType> used(result.points.size(), -1);
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(result.boundaryFaces.size()),
    3 * static_cast<vtkIdType>(result.boundaryFaces.size()));
  for (const auto& face : result.boundaryFaces)
  {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType& id = used[static_cast<std::size_t>(face[k])];
      if (id < 0)
      {
        id = points->InsertNextPoint(result.points[face[k]].data());
      }
      ids[k] = id;
    }
    triangles->InsertNextCell(3, ids);
  }
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  vtkNew<vtkIntArray> tags;
  tags->SetName(metricalign::names::BoundaryRegion);
  tags->SetNumberOfTuples(static_cast<vtkIdType>(result.boundaryFaces.size()));
  for (std::size_t f = 0; f < result.boundaryFaces.size(); ++f)
  {
    tags->SetValue(static_cast<vtkIdType>(f),
      f < result.boundaryFaceTags.size() ? result.boundaryFaceTags[f] : 0);
  }
  surface->GetCellData()->AddArray(tags);
  return surface;
}
} // namespace

vtkMetricAlignedMesher::vtkMetricAlignedMesher()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
  this->SetRegionArrayName(metricalign::names::RegionId);
  this->SetBoundaryRegionArrayName(metricalign::names::BoundaryRegion);
}

vtkMetricAlignedMesher::~vtkMetricAlignedMesher()
{
  this->SetRegionArrayName(nullptr);
  this->SetBoundaryRegionArrayName(nullptr);
}

int vtkMetricAlignedMesher::FillInputPortInformation(int, vtkInformation* info)
{
  // A composite input is taken whole (MetricAlignMergeBlocks.h), not block by block.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkMetricAlignedMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkMetricAlignedMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* piece = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  metricalign::MergedBlocks blocks;
  auto* composite = vtkCompositeDataSet::GetData(inputVector[0], 0);
  if (composite)
  {
    blocks = metricalign::mergeVolumeBlocks(
      composite, this->RegionArrayName, this->BoundaryRegionArrayName);
    piece = blocks.grid;
    if (blocks.skippedBlocks > 0)
    {
      vtkWarningMacro(<< blocks.skippedBlocks
                      << " input blocks have neither 3D cells nor faces (lines or points) and "
                         "were left out.");
    }
    if (blocks.unmatchedFaces > 0)
    {
      vtkWarningMacro(<< blocks.unmatchedFaces
                      << " faces of the boundary-patch blocks have a point that no volume block "
                         "has; they were left out of the boundary regions.");
    }
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* boundary = vtkPolyData::GetData(outputVector, 1);
  // The domain is meshed as a whole, on rank 0 under MPI (the other ranks' outputs stay
  // empty); collective, so before any early return.
  const vtkSmartPointer<vtkUnstructuredGrid> whole =
    metricalign::gatherPieces(piece, metricalign::GatherTo::FirstRank);
  vtkUnstructuredGrid* input = whole;
  if (!piece || !output || !boundary)
  {
    vtkErrorMacro("Metric Aligned Mesher needs an unstructured grid on its input.");
    return 0;
  }
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    if (input && composite && (blocks.skippedBlocks > 0 || blocks.unmatchedFaces > 0))
    {
      vtkErrorMacro("The multiblock input has no block with 3D cells: nothing to mesh (blocks "
                    "of faces only tag the boundary of a volume block).");
      return 0;
    }
    return 1; // empty in (or another rank meshes the domain), empty out
  }

  int association = -1;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, input, association);
  std::vector<Metric> metrics;
  std::string error;
  std::string warning;
  if (!readInputMetrics(input, selected, association, this->GetInputArrayInformation(0),
        this->RepairMetric, metrics, error, warning))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }

  this->SetProgressText("tetrahedralising the input");
  // Cells that carry their own copies of shared points (blocks appended without merging,
  // per-zone exports) are read as one mesh: otherwise the copies leave an internal crack that
  // the mesher would keep as boundary. The tolerance only catches exact and round-off copies.
  const std::vector<Vec3> inputPoints = toCorePoints(input->GetPoints());
  const WeldResult weld = findInputCopies(inputPoints);
  TetrahedralizeResult cells = toCoreTetrahedra(input, &weld.canonical);
  if (!cells.ok)
  {
    vtkErrorMacro("Cannot use the input cells: " << cells.message);
    return 0;
  }
  if (cells.mesh.tets.empty())
  {
    vtkErrorMacro("The input has no 3D cells (" << input->GetNumberOfCells()
                                                << " cells, none of them volumetric).");
    return 0;
  }
  if (!cells.message.empty())
  {
    // Triangles and quads carrying the Boundary Region Array are not meshed but used.
    const bool patches = cells.skippedCells > 0 && this->BoundaryRegionArrayName &&
      input->GetCellData()->GetArray(this->BoundaryRegionArrayName);
    vtkWarningMacro(<< cells.message
                    << (patches
                           ? " (those carrying '" + std::string(this->BoundaryRegionArrayName) +
                             "' give the boundary regions)"
                           : std::string()));
  }
  if (weld.weldedPoints > 0)
  {
    vtkWarningMacro(
      << weld.weldedPoints
      << " input points coincide with other points (cells carrying their own copies of shared "
         "points); the copies were merged so the domain is meshed as one piece, without an "
         "internal crack.");
  }
  const HangingNodes hanging = findHangingNodes(cells.mesh);
  if (hanging.count > 0)
  {
    const Vec3& p = cells.mesh.points[static_cast<std::size_t>(hanging.example)];
    vtkWarningMacro(<< hanging.count
                    << " input boundary points lie on other boundary faces (hanging "
                       "nodes, e.g. point "
                    << hanging.example << " at (" << p[0] << ", " << p[1] << ", " << p[2]
                    << ")): cells there do not share their faces with their neighbours, so "
                       "the input has an internal crack, which the output keeps as boundary. "
                       "Give the coarser cells the hanging nodes (as polyhedra whose faces "
                       "carry them) to mesh the domain as one piece.");
  }
  completeSteinerMetrics(cells.mesh, metrics);
  if (this->Gradation > 0.0)
  {
    if (!(this->Gradation > 1.0))
    {
      vtkErrorMacro("Gradation must be above 1 (sizes grow by at most that factor per unit "
                    "metric length), or 0 for none; it is "
        << this->Gradation << ".");
      return 0;
    }
    this->SetProgressText("grading the metric");
    AlgorithmProgress gradationProgress(this, 0.0, kGradationShare);
    GradationResult graded;
    try
    {
      graded = applyGradationOnTets(
        metrics, cells.mesh.points, cells.mesh.tets, this->Gradation, &gradationProgress);
    }
    catch (const AbortedError&)
    {
      return 1; // aborted: empty output, as when the mesher is aborted
    }
    if (!graded.converged)
    {
      vtkWarningMacro("The metric gradation did not converge in "
        << graded.iterations << " sweeps over the input's edges; the metric is graded only "
        << "in part.");
    }
  }

  std::vector<int> tetRegion;
  vtkDataArray* regions =
    this->RegionArrayName ? input->GetCellData()->GetArray(this->RegionArrayName) : nullptr;
  if (regions)
  {
    tetRegion.resize(cells.mesh.tets.size());
    for (std::size_t t = 0; t < tetRegion.size(); ++t)
    {
      tetRegion[t] = static_cast<int>(regions->GetComponent(cells.parentCell[t], 0));
    }
  }

  this->SetProgressText("building the background mesh");
  const BackgroundMesh background(cells.mesh, std::move(metrics));

  AdaptInput adaptInput;
  adaptInput.points = &cells.mesh.points;
  adaptInput.tets = &cells.mesh.tets;
  adaptInput.tetRegion = regions ? &tetRegion : nullptr;
  adaptInput.metric = &background;
  adaptInput.pointMetrics = &background.pointMetrics();
  std::vector<std::array<int, 3>> taggedFaces;
  std::vector<int> faceTags;
  collectTaggedFaces(input, this->BoundaryRegionArrayName, weld.canonical, taggedFaces, faceTags);
  if (!taggedFaces.empty())
  {
    adaptInput.taggedFaces = &taggedFaces;
    adaptInput.faceTags = &faceTags;
  }
  AdaptOptions options;
  options.placement = static_cast<PointPlacement>(this->Placement);
  options.inputPoints = static_cast<metricalign::InputPoints>(this->InputPoints);
  options.featureAngleDeg = this->FeatureAngle;
  options.keepInputBoundary = this->KeepInputBoundary;
  options.refillLattice = this->RefillLattice;
  options.wallTraces = this->WallTraces;
  options.maxIterations = this->MaximumIterations;
  options.allowLargeOutput = this->AllowLargeOutput;
  // Even an allowed large output must fit: a metric scaled by 10^12 at two points asked for
  // 3.4e19 tets and grew past 4 GB within a minute. GetHostMemoryTotal is in KiB.
  vtksys::SystemInformation host;
  options.memoryBudgetBytes = 1024.0 * static_cast<double>(host.GetHostMemoryTotal());

  AlgorithmProgress progress(this, this->Gradation > 0.0 ? kGradationShare : 0.0, 0.85);
  const AdaptResult result = adaptMesh(adaptInput, options, progress);
  if (!result.ok)
  {
    if (this->CheckAbort())
    {
      return 1;
    }
    // Core names its option; the user sees the property.
    std::string reason = result.message;
    const std::string option = "allowLargeOutput";
    const std::size_t at = reason.find(option);
    if (at != std::string::npos)
    {
      reason.replace(at, option.size(), "'Allow Large Output'");
    }
    vtkErrorMacro("Mesh generation failed: " << reason);
    return 0;
  }
  for (const std::string& target : result.stats.targetsNotMet)
  {
    vtkWarningMacro("Target not met: " << target);
  }

  vtkSmartPointer<vtkUnstructuredGrid> grid = toVTKTetGrid(result.points, result.tets);
  output->ShallowCopy(grid);
  output->GetPointData()->AddArray(toVTKMetrics(result.pointMetrics, names::Metric));
  output->GetPointData()->SetActiveTensors(names::Metric);
  if (!result.tetRegion.empty())
  {
    vtkNew<vtkIntArray> region;
    region->SetName(this->RegionArrayName);
    region->SetNumberOfTuples(static_cast<vtkIdType>(result.tetRegion.size()));
    for (std::size_t t = 0; t < result.tetRegion.size(); ++t)
    {
      region->SetValue(static_cast<vtkIdType>(t), result.tetRegion[t]);
    }
    output->GetCellData()->AddArray(region);
  }
  vtkNew<vtkStringArray> json;
  json->SetName(names::AdaptSummaryJson);
  json->InsertNextValue(result.stats.toJson());
  output->GetFieldData()->AddArray(json);
  boundary->ShallowCopy(toVTKBoundary(result));
  if (this->TransferFields)
  {
    this->SetProgressText("transferring fields");
    AlgorithmProgress transferProgress(this, 0.85, 0.9);
    FieldTransferOptions transfer; // the output's own Metric and region ids win
    // The boundary-region ids live on the boundary patches' faces and go to output 1: carried
    // from the volume cells to the tets they were -1 everywhere.
    if (this->BoundaryRegionArrayName)
    {
      transfer.skip.push_back(this->BoundaryRegionArrayName);
    }
    try
    {
      transferFields(input, cells, background, output, transfer, &transferProgress);
    }
    catch (const AbortedError&)
    {
      output->Initialize();
      boundary->Initialize();
      return 1;
    }
  }
  if (this->ComputeQuality)
  {
    this->SetProgressText("measuring quality");
    AlgorithmProgress qualityProgress(this, 0.9, 1.0);
    MeshQualityOptions qualityOptions;
    try
    {
      const MeshQualityResult quality = computeMeshQuality(
        result.points, result.tets, result.pointMetrics, qualityOptions, qualityProgress);
      std::vector<vtkIdType> identity(result.tets.size());
      for (std::size_t t = 0; t < identity.size(); ++t)
      {
        identity[t] = static_cast<vtkIdType>(t);
      }
      addQualityArrays(output, quality, identity, output->GetNumberOfCells());
      addQualitySummary(output->GetFieldData(), quality.summary);
    }
    catch (const AbortedError&)
    {
      output->Initialize();
      boundary->Initialize();
      return 1;
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMetricAlignedMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Placement: " << this->Placement << "\n";
  os << indent << "InputPoints: " << this->InputPoints << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "KeepInputBoundary: " << this->KeepInputBoundary << "\n";
  os << indent << "RefillLattice: " << this->RefillLattice << "\n";
  os << indent << "WallTraces: " << this->WallTraces << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "AllowLargeOutput: " << this->AllowLargeOutput << "\n";
  os << indent << "RepairMetric: " << this->RepairMetric << "\n";
  os << indent << "ComputeQuality: " << this->ComputeQuality << "\n";
  os << indent << "TransferFields: " << this->TransferFields << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "")
     << "\n";
  os << indent << "BoundaryRegionArrayName: "
     << (this->BoundaryRegionArrayName ? this->BoundaryRegionArrayName : "") << "\n";
}
