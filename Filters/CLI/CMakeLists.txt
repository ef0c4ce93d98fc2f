# The `metricalign` command line tool: the same Core through the same VTK filters, for batch use.
# One Command*.cxx per sub-command group; the table of sub-commands is in metricalign.cxx.
file(GLOB metricalign_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
add_executable(metricalign ${metricalign_cli_sources})
target_link_libraries(metricalign PRIVATE
  MetricAlign::Filters
  MetricAlign::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::IOLegacy)
# Export XML_ParserCreate so VTK's XML reader uses the tool's deferral-free one
# (ExpatReparseDeferral.cxx: raw appended .vtu files are unreadable otherwise on Debian 12).
target_link_options(metricalign PRIVATE "LINKER:--export-dynamic-symbol=XML_ParserCreate")
target_link_libraries(metricalign PRIVATE ${CMAKE_DL_LIBS})
