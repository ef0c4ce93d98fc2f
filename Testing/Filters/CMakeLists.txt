# C++ tests of the VTK filters (against the MetricAlign::Filters module, no ParaView client).
file(GLOB metricalign_filter_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
# The CLI's progress printer is tested here too (it is a VTK observer, not a command).
add_executable(MetricAlignFilterTests ${metricalign_filter_tests}
  "${PROJECT_SOURCE_DIR}/Filters/CLI/ProgressPrinter.cxx")
target_include_directories(MetricAlignFilterTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/CLI")
target_link_libraries(MetricAlignFilterTests PRIVATE
  MetricAlign::Filters VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
gtest_discover_tests(MetricAlignFilterTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "filters")
