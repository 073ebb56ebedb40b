# The libFuzzer targets (SPLINEKIT_BUILD_FUZZERS, the fuzz preset): Clang with ASan and UBSan,
# every UBSan finding fatal. The two reader targets compile the CLI's reader sources
# (apps/cli/io/*.cpp) themselves, so no CMake build of the CLI is needed. fuzz/run.sh runs
# them on their seed corpora.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPLINEKIT_BUILD_FUZZERS needs Clang (libFuzzer): use the fuzz preset")
endif()
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(io ${PROJECT_SOURCE_DIR}/apps/cli/io)
# The exchange readers (exchange.hpp): one target per reader from one source, fuzz_exchange.cpp.
set(splinekit_fuzz_readers fuzz_step fuzz_iges fuzz_dxf fuzz_svg)
foreach(t IN ITEMS fuzz_document fuzz_points fuzz_construct fuzz_eval fuzz_gltf
                  ${splinekit_fuzz_readers})
  list(FIND splinekit_fuzz_readers ${t} reader)
  if(reader GREATER_EQUAL 0)
    add_executable(${t} fuzz_exchange.cpp)
    math(EXPR reader "${reader} + 1")
    target_compile_definitions(${t} PRIVATE SPLINEKIT_FUZZ_READER=${reader})
  else()
    add_executable(${t} ${t}.cpp)
  endif()
  target_link_libraries(${t} PRIVATE splinekit::splinekit)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${t} PRIVATE ${sanitize} -Wall -Wextra -Wno-unused-parameter)
  target_link_options(${t} PRIVATE ${sanitize})
  set_target_properties(${t} PROPERTIES COMPILE_WARNING_AS_ERROR ON)
endforeach()
# The readers once, for both reader targets.
add_library(splinekit_fuzz_io OBJECT ${io}/input.cpp ${io}/numbers.cpp ${io}/points.cpp
                                     ${io}/document.cpp)
target_include_directories(splinekit_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/apps/cli)
target_link_libraries(splinekit_fuzz_io PUBLIC splinekit::splinekit nlohmann_json::nlohmann_json
                                               fmt::fmt)
target_compile_options(splinekit_fuzz_io PRIVATE ${sanitize} -Wall -Wextra -Wno-unused-parameter)
set_target_properties(splinekit_fuzz_io PROPERTIES COMPILE_WARNING_AS_ERROR ON)
foreach(t IN ITEMS fuzz_document fuzz_points fuzz_gltf)
  target_link_libraries(${t} PRIVATE splinekit_fuzz_io)
endforeach()
# issue 17: the glTF reader (and the CLI's shared helpers it writes through)
target_sources(fuzz_gltf PRIVATE ${PROJECT_SOURCE_DIR}/apps/cli/exchange/gltf.cpp
                                 ${PROJECT_SOURCE_DIR}/apps/cli/common.cpp)
