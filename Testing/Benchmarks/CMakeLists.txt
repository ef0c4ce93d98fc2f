# Benchmarks print figures; they are not tests. Each bench_*.cxx is one executable
# built into bin/ (run them by hand or through Testing/Benchmarks/run_benchmarks.sh).
find_package(benchmark QUIET)
file(GLOB metricalign_core_benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cxx")
foreach (bench_source IN LISTS metricalign_core_benches)
  get_filename_component(bench_name "${bench_source}" NAME_WE)
  add_executable(${bench_name} "${bench_source}")
  target_link_libraries(${bench_name} PRIVATE MetricAlign::Core)
  if (benchmark_FOUND)
    target_link_libraries(${bench_name} PRIVATE benchmark::benchmark)
  endif ()
endforeach ()
