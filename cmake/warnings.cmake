# splinekit_warnings(target): the warning set for splinekit's own targets only.
# Errors come from CMAKE_COMPILE_WARNING_AS_ERROR (the ci and asan presets set it).
function(splinekit_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4 /permissive-)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # Clang's -Wconversion includes -Wsign-conversion, GCC's (in C++) does not: one warning
      # set on both compilers, the one the code is written to.
      target_compile_options(${target} PRIVATE -Wno-sign-conversion)
    endif()
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      # GCC 12 at -O3 reports -Wrestrict inside libstdc++'s std::string (GCC bug 105329) and
      # -Warray-bounds / -Wstringop-* on paths that an earlier check throws out of (GCC bugs
      # 104165, 106199): false positives, not our code. Clang builds and ASan keep these
      # checks; only GCC 12 drops them.
      target_compile_options(${target} PRIVATE -Wno-restrict -Wno-array-bounds
                                               -Wno-stringop-overflow -Wno-stringop-overread)
    endif()
  endif()
endfunction()
