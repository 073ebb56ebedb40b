# The exchange formats checked by independent readers (issue 17): OpenCASCADE's STEP and IGES
# readers (Debian's libocct-data-exchange-dev; occt_reader.cpp) and ezdxf for DXF
# (Debian's python3-ezdxf; check_ezdxf.py). scripts/setup.sh installs both; when one is
# missing its test still runs and reports SKIPPED with the package to install.
set(splinekit_occt_libs TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKIGES TKXSBase TKBRep TKTopAlgo
                        TKShHealing TKGeomBase TKG3d TKG2d TKMath TKernel)
find_path(SPLINEKIT_OCCT_INCLUDE_DIR STEPControl_Reader.hxx PATH_SUFFIXES opencascade)
set(splinekit_occt_found ${SPLINEKIT_OCCT_INCLUDE_DIR})
set(splinekit_occt_link)
foreach(lib IN LISTS splinekit_occt_libs)
  find_library(SPLINEKIT_OCCT_${lib} ${lib})
  if(NOT SPLINEKIT_OCCT_${lib})
    set(splinekit_occt_found OFF)
  endif()
  list(APPEND splinekit_occt_link ${SPLINEKIT_OCCT_${lib}})
endforeach()

if(splinekit_occt_found)
  add_executable(occt_reader occt_reader.cpp)
  target_include_directories(occt_reader SYSTEM PRIVATE ${SPLINEKIT_OCCT_INCLUDE_DIR})
  target_link_libraries(occt_reader PRIVATE ${splinekit_occt_link})
  target_compile_features(occt_reader PRIVATE cxx_std_17)

  add_executable(exchange_occt_test occt_test.cpp)
  target_link_libraries(exchange_occt_test PRIVATE splinekit::splinekit splinekit_test_support
                                                   GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(exchange_occt_test
                             PRIVATE SPLINEKIT_OCCT_READER="$<TARGET_FILE:occt_reader>")
  add_dependencies(exchange_occt_test occt_reader)
  splinekit_warnings(exchange_occt_test)
  add_test(NAME exchange.occt COMMAND exchange_occt_test)
  set_tests_properties(exchange.occt PROPERTIES LABELS "exchange;unit" TIMEOUT 120)
else()
  add_test(NAME exchange.occt
           COMMAND sh -c "echo 'SKIPPED: OpenCASCADE not found; apt-get install libocct-data-exchange-dev'; exit 77")
  set_tests_properties(exchange.occt PROPERTIES LABELS "exchange;unit" SKIP_RETURN_CODE 77)
endif()

# DXF against ezdxf, through the command-line tool (export / import / eval).
if(SPLINEKIT_BUILD_CLI)
  find_program(SPLINEKIT_EXCHANGE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME exchange.ezdxf
           COMMAND ${SPLINEKIT_EXCHANGE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_ezdxf.py
                   $<TARGET_FILE:splinekit_cli> ${CMAKE_CURRENT_BINARY_DIR}/ezdxf)
  set_tests_properties(exchange.ezdxf PROPERTIES LABELS "exchange;cli" SKIP_RETURN_CODE 77
                                                 TIMEOUT 120)
endif()
