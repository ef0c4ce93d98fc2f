paraview_add_plugin(MetricAlign
  VERSION "${PROJECT_VERSION}"
  MODULES MetricAlign::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/AnalyticMetric.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/MetricMeshQuality.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/MetricAlignedMesher.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/MetricFromField.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/MetricTransferFields.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/GammaMeshReader.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/GammaMeshWriter.xml")
