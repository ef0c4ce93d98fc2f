# The `metricalign` command line tool: the same Core through the same VTK filters, for batch use.
add_executable(metricalign metricalign.cxx)
target_link_libraries(metricalign PRIVATE
  MetricAlign::Filters
  MetricAlign::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::IOLegacy)
