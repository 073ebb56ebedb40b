# Benchmarks (SPLINEKIT_BUILD_BENCHMARKS, on in the ci preset). Nothing here runs in ctest
# except one smoke test of a few seconds (valid JSON lines, checksums vs committed reference).
#
# SPLINEKIT_BENCH_NATIVE (default ON): compile the benchmark programs for the build machine
# (-march=native), as the peer harness compiles the header-only peers. The library itself
# stays portable; this is the documented way to reach AVX-512 (see docs/benchmarks.md).
option(SPLINEKIT_BENCH_NATIVE "Compile benchmark programs with -march=native" ON)

function(splinekit_bench_target target)
  target_link_libraries(${target} PRIVATE splinekit::splinekit)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(SPLINEKIT_BENCH_NATIVE AND NOT MSVC)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT MSVC)
    target_compile_options(${target} PRIVATE -O3)
  endif()
  splinekit_warnings(${target})
endfunction()

find_package(Threads REQUIRED)

add_executable(splinekit_workloads splinekit_workloads.cpp)
splinekit_bench_target(splinekit_workloads)
target_link_libraries(splinekit_workloads PRIVATE Threads::Threads)

add_executable(splinekit_scaling scaling.cpp)
splinekit_bench_target(splinekit_scaling)
target_link_libraries(splinekit_scaling PRIVATE Threads::Threads)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(splinekit_kernels kernels.cpp)
  splinekit_bench_target(splinekit_kernels)
  target_link_libraries(splinekit_kernels PRIVATE benchmark::benchmark Threads::Threads)
endif()

# Peer comparison: our own cases for the Debian-packaged peers (scripts/setup-bench.sh).
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_package(GSL QUIET)
find_package(Boost 1.74 QUIET)
find_package(ALGLIB QUIET PATHS /usr/lib/x86_64-linux-gnu/cmake/ALGLIB)
find_path(SPLINEKIT_GLM_INCLUDE glm/gtx/spline.hpp)
if(Eigen3_FOUND AND GSL_FOUND AND Boost_FOUND AND ALGLIB_FOUND AND SPLINEKIT_GLM_INCLUDE)
  add_executable(splinekit_peers peers_compare.cpp)
  splinekit_bench_target(splinekit_peers)
  # the peers' own headers are not held to our warning set
  target_include_directories(splinekit_peers SYSTEM PRIVATE ${ALGLIB_INCLUDE_DIRS}
                                                        ${SPLINEKIT_GLM_INCLUDE})
  target_link_libraries(splinekit_peers PRIVATE Eigen3::Eigen GSL::gsl Boost::boost ${ALGLIB_LIB}
                                                Threads::Threads)
else()
  message(STATUS "splinekit: peer libraries not found, splinekit_peers not built "
                 "(run scripts/setup-bench.sh)")
endif()

# Smoke test: W1/W2 with one repetition; the checker parses every line as JSON and compares
# the checksums with bench/reference/checksums.json (SciPy, bench/reference/generate.py).
add_executable(splinekit_bench_check check_json.cpp)
splinekit_warnings(splinekit_bench_check)
target_compile_features(splinekit_bench_check PRIVATE cxx_std_20)
if(SPLINEKIT_BUILD_TESTS)
  add_test(NAME bench_workloads_smoke
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:splinekit_workloads>
                   -DCHECKER=$<TARGET_FILE:splinekit_bench_check>
                   -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/reference/checksums.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  set_tests_properties(bench_workloads_smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()

# Gridded bicubic evaluation against SciPy's RectBivariateSpline (bench/grid_scipy.py).
add_executable(splinekit_grid_eval grid_eval.cpp)
splinekit_bench_target(splinekit_grid_eval)
# Surfaces against OpenCASCADE (issue 16; Debian's libocct-modeling-data-dev) — with
# bench/surface_scipy.py for the SciPy side (docs/benchmarks.md, "Surfaces").
include(${PROJECT_SOURCE_DIR}/cmake/find_occt.cmake)
if(SPLINEKIT_OCCT_FOUND)
  add_executable(splinekit_surface_compare surface_compare.cpp)
  splinekit_bench_target(splinekit_surface_compare)
  target_include_directories(splinekit_surface_compare SYSTEM PRIVATE ${SPLINEKIT_OCCT_INCLUDE})
  target_link_libraries(splinekit_surface_compare PRIVATE ${SPLINEKIT_OCCT_LIBS} Threads::Threads)
endif()
