# Fuzzing the Gamma mesh readers. The replay driver (any compiler) runs the libFuzzer entry
# point over deterministic mutations inside ctest; the real libFuzzer target needs Clang.
# Both compile the Gamma sources themselves so that sanitizers instrument the reader too.
option(METRICALIGN_BUILD_FUZZERS "Build the libFuzzer targets (Clang only)" OFF)

file(GLOB metricalign_gamma_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Core/io/Gamma*.cxx")

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined")
check_cxx_source_compiles("int main() { return 0; }" METRICALIGN_HAVE_ASAN)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)

add_executable(replay_gamma_mesh replay_gamma_mesh.cxx fuzz_gamma_mesh.cxx
  ${metricalign_gamma_sources})
target_include_directories(replay_gamma_mesh PRIVATE "${PROJECT_SOURCE_DIR}/Core")
target_link_libraries(replay_gamma_mesh PRIVATE Eigen3::Eigen)
if (METRICALIGN_HAVE_ASAN)
  target_compile_options(replay_gamma_mesh PRIVATE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(replay_gamma_mesh PRIVATE -fsanitize=address,undefined)
endif ()
add_test(NAME fuzz.replay_gamma_mesh COMMAND replay_gamma_mesh 4000)
set_tests_properties(fuzz.replay_gamma_mesh PROPERTIES LABELS "core;fuzz" TIMEOUT 600)

if (METRICALIGN_BUILD_FUZZERS)
  if (CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_gamma_mesh fuzz_gamma_mesh.cxx ${metricalign_gamma_sources})
    target_include_directories(fuzz_gamma_mesh PRIVATE "${PROJECT_SOURCE_DIR}/Core")
    target_link_libraries(fuzz_gamma_mesh PRIVATE Eigen3::Eigen)
    target_compile_options(fuzz_gamma_mesh PRIVATE -g -fsanitize=fuzzer,address,undefined
      -fno-sanitize-recover=all)
    target_link_options(fuzz_gamma_mesh PRIVATE -fsanitize=fuzzer,address,undefined)
  else ()
    message(WARNING "METRICALIGN_BUILD_FUZZERS needs Clang: fuzz_gamma_mesh is not built")
  endif ()
endif ()
