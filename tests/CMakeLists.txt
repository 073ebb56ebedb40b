find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/unit/*_test.cpp and tests/property/*_test.cpp is one test executable, so that
# engineers adding a family add a file and nothing else.
file(GLOB splinekit_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/property/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*_test.cpp)
foreach(src IN LISTS splinekit_test_sources)
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(kind ${src} DIRECTORY)
  get_filename_component(kind ${kind} NAME)
  set(target ${kind}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE splinekit::splinekit GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE
                             SPLINEKIT_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference/data")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  splinekit_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${kind})
endforeach()

# The batch paths again with -march=native, so that the AVX-512 kernels (compiled only where
# the target has them) are tested on machines that do; the build machine runs them.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native splinekit_has_march_native)
if(splinekit_has_march_native)
  foreach(name IN ITEMS batch_stores uniform_cubic_spline)
    set(target unit_${name}_native)
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/unit/${name}_test.cpp)
    target_link_libraries(${target} PRIVATE splinekit::splinekit GTest::gtest_main GTest::gmock)
    target_compile_options(${target} PRIVATE -march=native)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    splinekit_warnings(${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_PREFIX native. PROPERTIES LABELS unit)
  endforeach()
endif()

# Each public header compiles on its own.
file(GLOB splinekit_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/splinekit/*.hpp)
set(header_sources)
foreach(h IN LISTS splinekit_public_headers)
  get_filename_component(hn ${h} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/compile/header_${hn}.cpp)
  file(CONFIGURE OUTPUT ${out} CONTENT "#include <splinekit/${hn}.hpp>\n#include <splinekit/${hn}.hpp>\n")
  list(APPEND header_sources ${out})
endforeach()
add_library(splinekit_header_check OBJECT ${header_sources})
target_link_libraries(splinekit_header_check PRIVATE splinekit::splinekit)
splinekit_warnings(splinekit_header_check)

if(SPLINEKIT_BUILD_CLI)
  add_subdirectory(cli)
  add_subdirectory(cli_corpus)
  add_subdirectory(docs)
endif()
