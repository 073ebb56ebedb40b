# The two consumer projects as ctest tests (label "package"): one against this build tree
# installed into build/<preset>/package/prefix (find_package), one with the source tree as a
# subdirectory. Both reuse this build's compiler; the library is header-only, so nothing of
# splinekit is rebuilt, only consumer.cpp (twice: once per way of finding the package).
option(SPLINEKIT_TEST_PACKAGE "Register the package-consumer tests" ON)
if(NOT SPLINEKIT_TEST_PACKAGE)
  return()
endif()
set(work ${PROJECT_BINARY_DIR}/package)
set(common -DWORK=${work} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
           -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} -DSTEP=install -DBUILD=${PROJECT_BINARY_DIR} ${common} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DSTEP=find_package -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/find_package
                 ${common} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
add_test(NAME package.add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DSTEP=add_subdirectory
                 -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory ${common} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP splinekit_installed LABELS package)
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED splinekit_installed
                                                     LABELS package TIMEOUT 300)
set_tests_properties(package.add_subdirectory PROPERTIES LABELS package TIMEOUT 300)
