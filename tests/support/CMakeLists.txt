# Shared helpers of the test executables (headers in tests/support/, included as
# "support/NAME.hpp" is not needed: the directory is on the include path).
add_library(splinekit_test_support INTERFACE)
target_include_directories(splinekit_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(splinekit_test_support INTERFACE
                           SPLINEKIT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference/data")
