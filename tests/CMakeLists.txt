find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/test_groups.cmake)
add_subdirectory(support)

# Test executables: one per area, not one per file (each test file instantiates the header-only
# library again, so 54 executables cost 54 instantiations and 54 links). Within an area the
# files are compiled in groups of SPLINEKIT_TEST_GROUP_SIZE per translation unit; each file is
# wrapped in a namespace of its own (cmake/test_groups.cmake), so file-local helpers of the
# same name do not collide. A new *_test.cpp joins its area by its name (the lists below) or,
# when it is in none, the area "<dir>_misc": adding a file is still all it takes.
set(SPLINEKIT_TEST_GROUP_SIZE 10 CACHE STRING
    "Test files per translation unit (1: every file on its own, as a developer may prefer)")

set(unit_forms basis bezier bspline convert exercises knots nurbs ppoly rational segment)
set(unit_interp cardinal catmull_rom cubic_lanes cubic_spline cubic_stream fit hermite interpolate
                interpolate_fast kochanek_bartels monotone uniform_cubic_spline)
set(unit_geometry arc_length bounds flatten frames geometry_forms intersect project reparam
                  self_intersect_cusp zero_speed_geometry)
set(unit_batch batch batch_stores)
# issues 12 and 19's last edges (interpolants' keys through every evaluation path, elevation)
# and every ISA level of the dispatched kernels against the baseline (isa.hpp)
set(unit_keys interpolant_keys elevation isa_dispatch)
# compile_archetype explicitly instantiates every form for four scalar types (it checks that
# each member compiles); explicit instantiations may not sit in a wrapping namespace.
set(unit_archetype compile_archetype)
set(property_threads robust_threads)  # alone, so that the TSan build compiles only this
# Calculus, periodic splines, smoothing splines and automatic knots (issue 15): one area per
# kind of test, so that each adds one executable, not one per feature.
set(unit_analysis calculus calculus_property fit_auto periodic smoothing)
set(property_analysis periodic_eval smoothing)
set(unit_smoothing_periodic smoothing_periodic calculus_periodic)  # issue 15 remainders: small, alone
set(reference_analysis calculus_reference fit_auto_reference periodic_reference
                       smoothing_reference)
# Surfaces and gridded data (issue 16)
set(unit_surface surface surface_ops surface_batch)
set(unit_surfgeo surface_primitives surface_mesh surface_geometry)  # primitives, meshes, geometry
set(unit_grid surface_fit grid_spline)  # interpolation and fitting on grids
set(reference_grid grid_reference)
# issue 17: rotation splines and glTF samplers; CAD exchange (STEP, IGES, DXF, SVG); the CAD
# curve toolkit (edits, conics, offsets)
set(unit_animation rotation gltf)
set(unit_exchange exchange)
set(unit_cad curve_edit conics offset)
# issue 13's construction speed: unpivoted B-spline interpolation, PCHIP's streaming pass
set(unit_construct interpolate_unpivoted pchip_stream)
set(splinekit_test_areas unit_forms unit_interp unit_geometry unit_batch unit_archetype
                         unit_analysis property_analysis reference_analysis property_threads
                         unit_keys unit_smoothing_periodic unit_surface unit_surfgeo unit_grid reference_grid
                         unit_animation unit_exchange unit_cad unit_construct)

file(GLOB splinekit_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/property/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*_test.cpp)
# isa_fma_test.cpp is compiled with SPLINEKIT_DISPATCH_FMA, alone (unit_isa_fma, below)
list(FILTER splinekit_test_sources EXCLUDE REGEX "/isa_fma_test\\.cpp$")
set(splinekit_test_extra_areas)
foreach(src IN LISTS splinekit_test_sources)
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_test$" "" name ${name})
  get_filename_component(kind ${src} DIRECTORY)
  get_filename_component(kind ${kind} NAME)
  set(area)
  foreach(a IN LISTS splinekit_test_areas)
    if(a MATCHES "^${kind}_" AND name IN_LIST ${a})
      set(area ${a})
    endif()
  endforeach()
  if(NOT area)
    if(kind STREQUAL "unit")
      set(area unit_misc)
    else()
      set(area ${kind})  # property, reference: one executable each
    endif()
    list(APPEND splinekit_test_extra_areas ${area})
  endif()
  list(APPEND ${area}_sources ${src})
endforeach()
list(REMOVE_DUPLICATES splinekit_test_extra_areas)

foreach(area IN LISTS splinekit_test_areas splinekit_test_extra_areas)
  if(NOT ${area}_sources)
    continue()
  endif()
  string(REGEX REPLACE "_.*" "" kind ${area})
  set(group_size ${SPLINEKIT_TEST_GROUP_SIZE})
  if(area STREQUAL "unit_archetype")
    set(group_size 1)
  endif()
  splinekit_test_executable(${area} GROUP_SIZE ${group_size} LABELS ${kind} ${area}
                            SOURCES ${${area}_sources})
endforeach()

# Group sources of an earlier configuration (another SPLINEKIT_TEST_GROUP_SIZE) go.
file(GLOB stale_groups ${CMAKE_CURRENT_BINARY_DIR}/groups/*.cpp)

# The batch paths again with -march=native, so that the AVX-512 kernels (compiled only where
# the target has them) are tested on machines that do; the build machine runs them.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native splinekit_has_march_native)
if(splinekit_has_march_native)
  splinekit_test_executable(unit_native OWN_PCH GROUP_SIZE ${SPLINEKIT_TEST_GROUP_SIZE}
                            TEST_PREFIX native. LABELS unit unit_native
                            SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/unit/batch_stores_test.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/unit/uniform_cubic_spline_test.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/unit/interpolant_keys_test.cpp)
  target_compile_options(unit_native PRIVATE -march=native)
endif()

# The dispatched kernels with SPLINEKIT_DISPATCH_FMA (the v3/v4 wrappers contract): within
# the bounds of docs/dispatch.md ("FMA"). Its own executable and PCH: the macro changes inline
# functions, so no other translation unit may be linked with it.
splinekit_test_executable(unit_isa_fma OWN_PCH GROUP_SIZE 1 LABELS unit unit_isa_fma
                          SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/unit/isa_fma_test.cpp)
target_compile_definitions(unit_isa_fma PRIVATE SPLINEKIT_DISPATCH_FMA)

get_property(current_groups GLOBAL PROPERTY splinekit_test_group_files)
if(current_groups)
  list(REMOVE_ITEM stale_groups ${current_groups})
endif()
if(stale_groups)
  file(REMOVE ${stale_groups})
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

add_subdirectory(package)
add_subdirectory(exchange)  # independent readers of the exchange formats (issue 17)
if(SPLINEKIT_BUILD_CLI)
  add_subdirectory(cli)
  add_subdirectory(cli_corpus)
  add_subdirectory(docs)
endif()

# OpenCASCADE as an independent implementation of the surface forms (issue 16): built only
# when it is found (Debian's libocct-modeling-data-dev, installed by scripts/setup.sh).
include(${PROJECT_SOURCE_DIR}/cmake/find_occt.cmake)
if(SPLINEKIT_OCCT_FOUND)
  add_executable(surface_occt_test occt/surface_occt_test.cpp)
  target_include_directories(surface_occt_test SYSTEM PRIVATE ${SPLINEKIT_OCCT_INCLUDE})
  target_link_libraries(surface_occt_test PRIVATE splinekit::splinekit ${SPLINEKIT_OCCT_LIBS})
  add_test(NAME surface_occt COMMAND surface_occt_test)
endif()
