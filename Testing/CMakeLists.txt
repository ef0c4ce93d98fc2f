# Core unit tests: GoogleTest, no VTK, no X. Every Testing/Core/*.cxx joins one executable.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB metricalign_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/*.cxx")
add_executable(MetricAlignCoreTests ${metricalign_core_tests})
target_link_libraries(MetricAlignCoreTests PRIVATE MetricAlign::Core GTest::gtest GTest::gtest_main)
gtest_discover_tests(MetricAlignCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "core")

if (METRICALIGN_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
add_subdirectory(Fuzz)

if (METRICALIGN_BUILD_PLUGIN)
  add_subdirectory(Filters)
  add_subdirectory(Python)
endif ()
