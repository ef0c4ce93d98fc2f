# MetricAlign::Filters: the VTK module, the only layer that knows both VTK and Core.
# Built statically into the plugin (ParaView's ElevationFilter pattern) and linked by the CLI.
set(classes
  vtkAnalyticMetric
  vtkMetricMeshQuality
  vtkMetricAlignedMesher
  vtkMetricFromField
  vtkMetricTransferFields
  vtkGammaMeshReader
  vtkGammaMeshWriter)

set(private_sources
  MetricAlignVTKConversion.cxx
  MetricAlignFieldTransfer.cxx
  MetricAlignGatherPieces.cxx
  MetricAlignMergeBlocks.cxx
  MetricQualityArrays.cxx)
set(private_headers
  MetricAlignArrayNames.h
  MetricAlignVTKConversion.h
  MetricAlignFieldTransfer.h
  MetricAlignGatherPieces.h
  MetricAlignMergeBlocks.h
  MetricQualityArrays.h)

vtk_module_add_module(MetricAlign::Filters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(MetricAlign::Filters PRIVATE MetricAlign::Core)
