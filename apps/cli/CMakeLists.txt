# The splinekit command-line tool. Document and point readers/writers live in a small static
# library (splinekit_cli_io) so that fuzzers and other tools can reuse them; the executable
# adds one source file per subcommand.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)

add_library(splinekit_cli_io STATIC io/input.cpp io/numbers.cpp io/points.cpp io/document.cpp
                                    io/surface_document.cpp io/rotation_document.cpp)
target_include_directories(splinekit_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(splinekit_cli_io PUBLIC splinekit::splinekit nlohmann_json::nlohmann_json
                                              fmt::fmt)
splinekit_warnings(splinekit_cli_io)
target_sources(splinekit_cli_io PRIVATE io/grid_input.cpp)  # surface interpolate/fit's GRID

# The gallery's example inputs (examples/data) are compiled in, so the installed tool needs
# no data files.
set(splinekit_example_dir ${PROJECT_SOURCE_DIR}/examples/data)
file(GLOB splinekit_example_files CONFIGURE_DEPENDS ${splinekit_example_dir}/*.json
     ${splinekit_example_dir}/*.csv)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DDIR=${splinekit_example_dir} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  DEPENDS ${splinekit_example_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  COMMENT "Embedding examples/data into the CLI")

set(splinekit_cli_sources
    main.cpp
    common.cpp
    plot.cpp
    cmd_basis.cpp
    cmd_segment.cpp
    cmd_interpolate.cpp
    cmd_fit.cpp
    cmd_smooth.cpp
    cmd_eval.cpp
    cmd_sample.cpp
    cmd_convert.cpp
    cmd_length.cpp
    cmd_closest.cpp
    cmd_flatten.cpp
    cmd_bounds.cpp
    cmd_insert_knot.cpp
    cmd_split.cpp
    cmd_elevate.cpp
    cmd_reduce.cpp
    cmd_plot.cpp
    cmd_gallery.cpp
    ${embedded})
# splinekit bench: the runner of bench/workloads.hpp (register_bench_command).
list(APPEND splinekit_cli_sources cmd_bench.cpp)
# calculus: integrate, antiderivative, solve, extrema (calculus_common.hpp).
list(APPEND splinekit_cli_sources cmd_integrate.cpp cmd_antiderivative.cpp cmd_solve.cpp
     cmd_extrema.cpp)
# surfaces: the `surface` group (cmd_surface.cpp) and one file per surface subcommand.
list(APPEND splinekit_cli_sources cmd_surface.cpp cmd_surface_eval.cpp)
# issue 17: rotation documents (cmd_rotation.cpp; eval reads them too), glTF files.
list(APPEND splinekit_cli_sources cmd_rotation.cpp cmd_gltf.cpp exchange/gltf.cpp)
# exchange formats: export, import (exchange/formats.cpp: the table of formats).
list(APPEND splinekit_cli_sources cmd_export.cpp cmd_import.cpp exchange/formats.cpp)
# the CAD curve toolkit (cad_common.hpp)
list(APPEND splinekit_cli_sources cmd_reverse.cpp cmd_subcurve.cpp cmd_join.cpp cmd_transform.cpp
     cmd_offset.cpp cmd_extend.cpp cmd_continuity.cpp cmd_reduce_degree.cpp cmd_arc.cpp
     cmd_ellipse.cpp)
list(APPEND splinekit_cli_sources cmd_surface_interpolate.cpp cmd_surface_fit.cpp)
# surface normals, curvatures and operations (issue 16)
list(APPEND splinekit_cli_sources cmd_surface_normal.cpp cmd_surface_curvature.cpp
     cmd_surface_insert_knot.cpp cmd_surface_elevate.cpp cmd_surface_iso.cpp cmd_surface_split.cpp)
list(APPEND splinekit_cli_sources cmd_surface_primitive.cpp cmd_surface_tessellate.cpp
     cmd_surface_plot.cpp cmd_surface_closest.cpp)
# surfaces from curves and intersections (issue 16's leftovers)
list(APPEND splinekit_cli_sources cmd_surface_intersect.cpp cmd_surface_revolve.cpp
     cmd_surface_extrude.cpp cmd_surface_loft.cpp cmd_surface_ruled.cpp)
add_executable(splinekit_cli ${splinekit_cli_sources})
set_target_properties(splinekit_cli PROPERTIES OUTPUT_NAME splinekit)
target_link_libraries(splinekit_cli PRIVATE splinekit_cli_io CLI11::CLI11)
target_precompile_headers(splinekit_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>
                          <fmt/format.h>)
splinekit_warnings(splinekit_cli)
if(SPLINEKIT_INSTALL)
  install(TARGETS splinekit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
