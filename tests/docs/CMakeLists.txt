# Every code block of README.md and docs/*.md is compiled or run (issue 19), one ctest test
# per page and kind:
#   docs.cpp.PAGE  PAGE's ```cpp blocks, compiled into one program (built with the tests:
#                  a stale example fails the build) that runs each block
#   docs.sh.PAGE   PAGE's ```sh blocks, run in a fresh temporary directory against the CLI
# docs/cli.md's ```console blocks are tests/cli's golden cases. A block that must not be
# compiled or run carries a `<!-- docs-test: skip REASON -->` line (see run_doc_blocks.py).
find_program(SPLINEKIT_DOCS_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPLINEKIT_DOCS_PYTHON3)
  find_program(SPLINEKIT_DOCS_PYTHON3 NAMES python3 REQUIRED)
endif()
set(extractor ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks.py)
file(GLOB doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(page IN LISTS doc_pages)
  get_filename_component(name ${page} NAME_WE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page})
  foreach(kind IN ITEMS cpp sh)
    execute_process(COMMAND ${SPLINEKIT_DOCS_PYTHON3} ${extractor} count ${page} ${kind}
                    OUTPUT_VARIABLE count OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    if(count EQUAL 0)
      continue()
    endif()
    if(kind STREQUAL cpp)
      set(src ${CMAKE_CURRENT_BINARY_DIR}/doc_${name}.cpp)
      add_custom_command(OUTPUT ${src}
                         COMMAND ${SPLINEKIT_DOCS_PYTHON3} ${extractor} cpp ${page} ${src}
                         DEPENDS ${page} ${extractor}
                         COMMENT "Extracting the C++ blocks of ${name}.md")
      add_executable(docs_${name} ${src})
      target_link_libraries(docs_${name} PRIVATE splinekit::splinekit)
      # Examples may leave a value unused; they are checked for compiling and running.
      set_target_properties(docs_${name} PROPERTIES COMPILE_WARNING_AS_ERROR OFF
                            RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/docs)
      add_test(NAME docs.cpp.${name} COMMAND docs_${name})
    else()
      add_test(NAME docs.sh.${name}
               COMMAND ${SPLINEKIT_DOCS_PYTHON3} ${extractor} sh ${page} $<TARGET_FILE:splinekit_cli>)
    endif()
    set_tests_properties(docs.${kind}.${name} PROPERTIES LABELS docs TIMEOUT 300)
  endforeach()
endforeach()
