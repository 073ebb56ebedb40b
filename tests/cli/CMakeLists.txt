# Golden-output and error tests of the splinekit CLI, one ctest test per case:
#   cli.doc.NAME     every example in docs/cli.md (the documentation is the golden file)
#   cli.golden.NAME  tests/cli/golden/NAME.cmd against NAME.expected
#   cli.error.NAME   tests/cli/errors/NAME.cmd: exit code, one-line message, empty stdout,
#                    no output file left behind
find_program(SPLINEKIT_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPLINEKIT_PYTHON3)
  find_program(SPLINEKIT_PYTHON3 NAMES python3 REQUIRED)
endif()
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_test.py)
set(repo ${PROJECT_SOURCE_DIR})

file(STRINGS ${repo}/docs/cli.md doc_tests REGEX "^<!-- test: [a-z0-9-]+ -->")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${repo}/docs/cli.md)
foreach(line IN LISTS doc_tests)
  string(REGEX REPLACE "^<!-- test: ([a-z0-9-]+) -->.*" "\\1" name "${line}")
  add_test(NAME cli.doc.${name} COMMAND ${SPLINEKIT_PYTHON3} ${runner} $<TARGET_FILE:splinekit_cli>
                                        ${repo} doc ${name})
  set_tests_properties(cli.doc.${name} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

file(GLOB golden CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.cmd)
foreach(f IN LISTS golden)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME cli.golden.${name} COMMAND ${SPLINEKIT_PYTHON3} ${runner}
                                           $<TARGET_FILE:splinekit_cli> ${repo} golden ${name})
  set_tests_properties(cli.golden.${name} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

file(GLOB errors CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/errors/*.cmd)
foreach(f IN LISTS errors)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME cli.error.${name} COMMAND ${SPLINEKIT_PYTHON3} ${runner}
                                          $<TARGET_FILE:splinekit_cli> ${repo} error ${name})
  set_tests_properties(cli.error.${name} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# issue 17: glTF files written by the CLI pass the Khronos validator (npm gltf-validator,
# installed into tests/gltf/node_modules by the test) and round-trip exactly.
find_program(SPLINEKIT_NODE node)
if(SPLINEKIT_NODE)
  add_test(NAME cli.gltf.validator COMMAND ${SPLINEKIT_PYTHON3} ${repo}/tests/gltf/run_gltf_test.py
                                           $<TARGET_FILE:splinekit_cli> ${repo})
  set_tests_properties(cli.gltf.validator PROPERTIES LABELS "cli;gltf" TIMEOUT 300)
endif()
# Meshes of `surface tessellate` read back by Debian's python3-meshio (scripts/setup.sh).
add_test(NAME cli.mesh_readback COMMAND ${SPLINEKIT_PYTHON3}
                                        ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_readback.py
                                        $<TARGET_FILE:splinekit_cli>)
set_tests_properties(cli.mesh_readback PROPERTIES LABELS cli TIMEOUT 120)
