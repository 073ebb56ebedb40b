# OpenCASCADE's four modelling-data libraries (Debian: libocct-modeling-data-dev) for the
# surface test and benchmark (issue 16). Sets SPLINEKIT_OCCT_FOUND, SPLINEKIT_OCCT_INCLUDE and
# SPLINEKIT_OCCT_LIBS.
# The libraries by name, not through OpenCASCADE's CMake package: Debian's exports targets that
# drag in TBB and others these four do not need.
find_path(SPLINEKIT_OCCT_INCLUDE Geom_BSplineSurface.hxx PATH_SUFFIXES opencascade)
set(SPLINEKIT_OCCT_LIBS)
foreach(lib TKG3d TKGeomBase TKMath TKernel)
  find_library(SPLINEKIT_OCCT_${lib} ${lib})
  list(APPEND SPLINEKIT_OCCT_LIBS ${SPLINEKIT_OCCT_${lib}})
endforeach()
if(SPLINEKIT_OCCT_INCLUDE AND SPLINEKIT_OCCT_TKG3d AND SPLINEKIT_OCCT_TKGeomBase
   AND SPLINEKIT_OCCT_TKMath AND SPLINEKIT_OCCT_TKernel)
  set(SPLINEKIT_OCCT_FOUND TRUE)
else()
  set(SPLINEKIT_OCCT_FOUND FALSE)
endif()
