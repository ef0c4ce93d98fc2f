# MetricAlign Core: the VTK-free library (C++17 + Eigen).
# Sources are collected per topic folder; each folder holds one concept per file.
file(GLOB metricalign_core_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/*.cxx")
file(GLOB metricalign_core_headers CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/*.h")

add_library(MetricAlignCore STATIC ${metricalign_core_sources} ${metricalign_core_headers})
add_library(MetricAlign::Core ALIAS MetricAlignCore)
set_target_properties(MetricAlignCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(MetricAlignCore PUBLIC cxx_std_17)
target_include_directories(MetricAlignCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MetricAlignCore PUBLIC Eigen3::Eigen Threads::Threads)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(MetricAlignCore PRIVATE -Wall -Wextra -Wpedantic
    $<$<BOOL:${METRICALIGN_WARNINGS_AS_ERRORS}>:-Werror>)
endif ()
