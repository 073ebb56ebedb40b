cmake_minimum_required(VERSION 3.25)
project(splinekit VERSION 0.1.0 DESCRIPTION "B-splines, NURBS and interpolating splines"
        LANGUAGES CXX)
include(GNUInstallDirs)

option(SPLINEKIT_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEKIT_BUILD_CLI "Build the command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEKIT_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEKIT_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(SPLINEKIT_BUILD_FUZZERS "Build the libFuzzer targets (Clang; see the fuzz preset)" OFF)
option(SPLINEKIT_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})
option(SPLINEKIT_CCACHE "Compile through ccache when it is installed" ${PROJECT_IS_TOP_LEVEL})

# ccache, unless a launcher was chosen already (or CCACHE_DISABLE=1 for a cold measurement).
if(SPLINEKIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SPLINEKIT_CCACHE_PROGRAM ccache)
  if(SPLINEKIT_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SPLINEKIT_CCACHE_PROGRAM})
  endif()
endif()

# The core: header-only, standard library only.
add_library(splinekit INTERFACE)
add_library(splinekit::splinekit ALIAS splinekit)
target_compile_features(splinekit INTERFACE cxx_std_20)
target_include_directories(splinekit INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_EXTENSIONS OFF)  # portable C++20, no GNU dialect
  # Executables of a preset's build land in build/<preset>/bin/.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  include(cmake/warnings.cmake)
endif()

if(SPLINEKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPLINEKIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SPLINEKIT_BUILD_CLI AND EXISTS ${PROJECT_SOURCE_DIR}/apps/cli/CMakeLists.txt)
  add_subdirectory(apps/cli)
endif()
if(SPLINEKIT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(SPLINEKIT_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(SPLINEKIT_INSTALL)
  include(CMakePackageConfigHelpers)
  set(cfg ${CMAKE_INSTALL_LIBDIR}/cmake/splinekit)
  install(TARGETS splinekit EXPORT splinekit-targets)
  install(DIRECTORY include/ TYPE INCLUDE)
  install(EXPORT splinekit-targets NAMESPACE splinekit:: DESTINATION ${cfg})
  configure_package_config_file(cmake/splinekit-config.cmake.in splinekit-config.cmake
                                INSTALL_DESTINATION ${cfg})
  write_basic_package_version_file(splinekit-config-version.cmake
                                   COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/splinekit-config.cmake
                ${PROJECT_BINARY_DIR}/splinekit-config-version.cmake DESTINATION ${cfg})
endif()
