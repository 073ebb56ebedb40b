# splinekit_test_executable(NAME SOURCES f... [GROUP_SIZE n] [LABELS l...] [TEST_PREFIX p]
#                           [OWN_PCH])
#
# One GoogleTest executable from many test files, compiled GROUP_SIZE files per translation
# unit. A group's generated source first includes every header its files include (quoted
# includes by absolute path), then includes each file inside a namespace named after it:
#
#   #include <gtest/gtest.h>               // the union of the files' #include lines
#   #include "/src/tests/unit/random_values.hpp"  // quoted includes beside the file: by path
#   namespace splinekit_tu_unit_bspline_test {
#   #include "/src/tests/unit/bspline_test.cpp"  // its own #includes are now no-ops
#   }
#
# so the library and GoogleTest are parsed and instantiated once per group instead of once
# per file, while each file keeps its own scope: two files may both define a helper `q` in an
# anonymous namespace. What a wrapped file may not do: open namespace splinekit or std,
# explicitly instantiate or specialize a library template (give such a file GROUP_SIZE 1),
# or #include anything after its first line of code.
#
# CMake's own UNITY_BUILD concatenates the files into one scope, which these tests (dozens of
# file-local `reals`, `q`, `message_of`, `eps` ...) do not survive.

# The headers every test group includes, precompiled once per preset (SPLINEKIT_TEST_PCH):
# GoogleTest, GoogleMock, the standard headers the tests use and the library's umbrella.
# Test executables with the common flags reuse one precompiled header (splinekit_test_pch);
# one with flags of its own (unit_native: -march=native) precompiles its own copy.
# Measured (docs/ci.md): with Clang (the asan preset) it saves ~2 s per group for 6 s once;
# with GCC 12 at -O2/-O3 a group compiles slower with it than without, so it is off there.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(splinekit_test_pch_default ON)
else()
  set(splinekit_test_pch_default OFF)
endif()
option(SPLINEKIT_TEST_PCH "Precompile the test executables' common headers"
       ${splinekit_test_pch_default})
# Release test executables compile at -O2, not CMake's -O3: a third less compile time, and
# the same IEEE arithmetic (neither level contracts or reassociates floating point). The
# library's users, the CLI, the examples and the benchmarks keep -O3.
set(SPLINEKIT_TEST_RELEASE_FLAGS "-O2" CACHE STRING
    "Compile options appended to the test executables in Release builds")
set(splinekit_test_pch_headers
    <gtest/gtest.h> <gmock/gmock.h> <algorithm> <array> <cmath> <cstdint> <cstdlib> <filesystem>
    <fstream> <functional> <limits> <map> <numbers> <random> <span> <sstream> <string>
    <utility> <vector> <splinekit/splinekit.hpp>)
if(SPLINEKIT_TEST_PCH)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pch/splinekit_test_pch.cpp
       CONTENT "// The object the test executables' precompiled header is made for.\n")
  add_library(splinekit_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch/splinekit_test_pch.cpp)
  target_link_libraries(splinekit_test_pch PRIVATE splinekit::splinekit splinekit_test_support
                                                   GTest::gtest GTest::gmock)
  target_precompile_headers(splinekit_test_pch PRIVATE ${splinekit_test_pch_headers})
  target_compile_options(splinekit_test_pch PRIVATE
                         "$<$<CONFIG:Release>:${SPLINEKIT_TEST_RELEASE_FLAGS}>")
  splinekit_warnings(splinekit_test_pch)
endif()

function(splinekit_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "OWN_PCH" "GROUP_SIZE;TEST_PREFIX" "SOURCES;LABELS")
  if(NOT arg_GROUP_SIZE)
    set(arg_GROUP_SIZE 1)
  endif()
  set(compiled)
  if(arg_GROUP_SIZE LESS_EQUAL 1)
    set(compiled ${arg_SOURCES})
  else()
    list(LENGTH arg_SOURCES n)
    math(EXPR groups "(${n} + ${arg_GROUP_SIZE} - 1) / ${arg_GROUP_SIZE}")
    # Spread the files evenly over the groups (7 files in groups of 6: 4 + 3, not 6 + 1).
    math(EXPR per "(${n} + ${groups} - 1) / ${groups}")
    set(index 0)
    set(group 0)
    set(includes)
    set(bodies)
    foreach(src IN LISTS arg_SOURCES)
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
      get_filename_component(dir ${src} DIRECTORY)
      get_filename_component(stem ${src} NAME_WE)
      get_filename_component(kind ${dir} NAME)
      file(STRINGS ${src} lines REGEX "^[ \t]*#[ \t]*include")
      foreach(line IN LISTS lines)
        if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
          get_filename_component(abs ${CMAKE_MATCH_1} ABSOLUTE BASE_DIR ${dir})
          if(EXISTS ${abs})  # else it is on the include path (tests/support)
            set(line "#include \"${abs}\"")
          endif()
        endif()
        list(APPEND includes "${line}")
      endforeach()
      string(APPEND bodies "namespace splinekit_tu_${kind}_${stem} {\n#include \"${src}\"\n}\n")
      math(EXPR index "${index} + 1")
      if(index EQUAL per OR index EQUAL n)
        list(REMOVE_DUPLICATES includes)
        list(JOIN includes "\n" include_text)
        set(out ${CMAKE_CURRENT_BINARY_DIR}/groups/${name}_${group}.cpp)
        file(CONFIGURE OUTPUT ${out} CONTENT
             "// Generated by cmake/test_groups.cmake: do not edit.\n${include_text}\n\n${bodies}"
             @ONLY)
        list(APPEND compiled ${out})
        set_property(GLOBAL APPEND PROPERTY splinekit_test_group_files ${out})
        math(EXPR group "${group} + 1")
        math(EXPR n "${n} - ${index}")
        set(index 0)
        set(includes)
        set(bodies)
      endif()
    endforeach()
  endif()
  add_executable(${name} ${compiled})
  target_link_libraries(${name} PRIVATE splinekit::splinekit splinekit_test_support
                                        GTest::gtest_main GTest::gmock)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  splinekit_warnings(${name})
  target_compile_options(${name} PRIVATE "$<$<CONFIG:Release>:${SPLINEKIT_TEST_RELEASE_FLAGS}>")
  if(SPLINEKIT_TEST_PCH AND arg_OWN_PCH)
    target_precompile_headers(${name} PRIVATE ${splinekit_test_pch_headers})
  elseif(SPLINEKIT_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM splinekit_test_pch)
  endif()
  set(prefix)
  if(arg_TEST_PREFIX)
    set(prefix TEST_PREFIX ${arg_TEST_PREFIX})
  endif()
  # Discovery runs the executable once with --gtest_list_tests; under ASan a large one needs
  # more than CMake's default 5 s.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 ${prefix} PROPERTIES LABELS "${arg_LABELS}")
endfunction()
