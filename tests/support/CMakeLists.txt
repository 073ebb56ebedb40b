# Shared helpers of the test executables (splinekit_test_support): the reference-data reader
# (reference_data.hpp) and random exchange records (exchange_curves.hpp). The directory is on the test executables' include path.
add_library(splinekit_test_support STATIC reference_data.cpp)
target_include_directories(splinekit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(splinekit_test_support PUBLIC
                           SPLINEKIT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference/data")
target_compile_features(splinekit_test_support PUBLIC cxx_std_20)
splinekit_warnings(splinekit_test_support)
