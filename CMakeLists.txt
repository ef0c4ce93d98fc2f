cmake_minimum_required(VERSION 3.16)
# C is needed by ParaView's MPI/HDF5 finders.
project(MetricAlign VERSION 0.1.0 LANGUAGES C CXX)

option(METRICALIGN_BUILD_PLUGIN "Build the VTK filters, the ParaView plugin and the CLI (needs ParaView)" ON)
option(METRICALIGN_BUILD_TESTING "Build the tests" ON)
option(METRICALIGN_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
option(METRICALIGN_WARNINGS_AS_ERRORS "Treat warnings in Core as errors" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

if (METRICALIGN_BUILD_TESTING)
  enable_testing()
endif ()

add_subdirectory(Core)

if (METRICALIGN_BUILD_PLUGIN)
  # Only the VTK bundled with ParaView: never find_package(VTK) on its own.
  find_package(ParaView 5.11 REQUIRED)
  set(BUILD_SHARED_LIBS ON)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS metricalign_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS ${metricalign_plugins})
  add_subdirectory(Filters/CLI)
endif ()

if (METRICALIGN_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
