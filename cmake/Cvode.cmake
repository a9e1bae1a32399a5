# Which CVODE the solver links (docs/performance.md, "CVODE"):
#   SMARM_CVODE=bundled  CVODE built here, optimised with the project's compiler and build type,
#                        static, from Debian's own source package of SUNDIALS 6.4 that
#                        packaging/fetch-cvode-source.sh unpacks (install-deps.sh runs it);
#                        only CVODE, serial, dense, no MPI, PETSc or Fortran;
#   SMARM_CVODE=system   Debian's libsundials-dev (built without optimisation);
#   SMARM_CVODE=auto     bundled where the source is there, else system (the default).
# Either gives the targets SUNDIALS::cvode, SUNDIALS::nvecserial and SUNDIALS::sunmatrixdense,
# and SMARM_CVODE_BUILD, one line saying which it is, for --version, About and the package.
set(SMARM_CVODE auto CACHE STRING "CVODE to link: auto, bundled or system")
set_property(CACHE SMARM_CVODE PROPERTY STRINGS auto bundled system)
if(DEFINED ENV{SMARM_SOURCE_CACHE})
  set(smarm_source_cache "$ENV{SMARM_SOURCE_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(smarm_source_cache "$ENV{XDG_CACHE_HOME}/smarm/sources")
else()
  set(smarm_source_cache "$ENV{HOME}/.cache/smarm/sources")
endif()
set(SMARM_CVODE_SOURCE "${smarm_source_cache}/sundials-6.4" CACHE PATH
    "Debian's SUNDIALS source, unpacked by packaging/fetch-cvode-source.sh")

set(smarm_cvode_mode ${SMARM_CVODE})
if(smarm_cvode_mode STREQUAL "auto")
  if(EXISTS "${SMARM_CVODE_SOURCE}/.smarm-unpacked")
    set(smarm_cvode_mode bundled)
  else()
    set(smarm_cvode_mode system)
    message(STATUS "CVODE: Debian's library (no source in ${SMARM_CVODE_SOURCE}: "
                   "bash packaging/fetch-cvode-source.sh builds it optimised)")
  endif()
endif()

if(smarm_cvode_mode STREQUAL "system")
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense)
  set(SMARM_CVODE_BUILD "system: Debian's libsundials-dev ${SUNDIALS_VERSION}, shared")
elseif(smarm_cvode_mode STREQUAL "bundled")
  if(NOT EXISTS "${SMARM_CVODE_SOURCE}/.smarm-unpacked")
    message(FATAL_ERROR "SMARM_CVODE=bundled: no unpacked source in ${SMARM_CVODE_SOURCE} "
                        "(run bash packaging/fetch-cvode-source.sh, or set SMARM_CVODE=system)")
  endif()
  file(STRINGS "${SMARM_CVODE_SOURCE}/.smarm-unpacked" smarm_cvode_version LIMIT_COUNT 1)
  enable_language(C)
  include(ExternalProject)
  set(prefix ${PROJECT_BINARY_DIR}/cvode-bundled)
  set(components cvode nvecserial sunmatrixdense)
  set(libraries)
  foreach(c IN LISTS components)
    list(APPEND libraries ${prefix}/lib/libsundials_${c}.a)
  endforeach()
  # Debian's own rules add -fcommon; the build type gives the optimisation they lose.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  set(c_flags "-fcommon ${CMAKE_C_FLAGS}")
  ExternalProject_Add(cvode_bundled
    SOURCE_DIR ${SMARM_CVODE_SOURCE}
    BINARY_DIR ${PROJECT_BINARY_DIR}/cvode-bundled-build
    INSTALL_DIR ${prefix}
    CMAKE_ARGS
      -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
      -DCMAKE_C_FLAGS=${c_flags}
      -DCMAKE_INSTALL_PREFIX=<INSTALL_DIR>
      -DCMAKE_INSTALL_LIBDIR=lib
      -DCMAKE_POSITION_INDEPENDENT_CODE=ON
      -DBUILD_STATIC_LIBS=ON -DBUILD_SHARED_LIBS=OFF
      -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF
      -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DBUILD_BENCHMARKS=OFF
      -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF
      -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF -DENABLE_PETSC=OFF
      -DENABLE_HYPRE=OFF -DENABLE_KLU=OFF -DENABLE_LAPACK=OFF -DSUNDIALS_BUILD_WITH_MONITORING=OFF
    BUILD_BYPRODUCTS ${libraries}
    UPDATE_COMMAND ""
    LOG_CONFIGURE ON LOG_BUILD ON LOG_INSTALL ON LOG_OUTPUT_ON_FAILURE ON)
  file(MAKE_DIRECTORY ${prefix}/include)  # an imported target's folder must exist
  foreach(c IN LISTS components)
    add_library(SUNDIALS::${c} STATIC IMPORTED GLOBAL)
    set_target_properties(SUNDIALS::${c} PROPERTIES
      IMPORTED_LOCATION ${prefix}/lib/libsundials_${c}.a
      INTERFACE_INCLUDE_DIRECTORIES ${prefix}/include)
    add_dependencies(SUNDIALS::${c} cvode_bundled)
  endforeach()
  set(SMARM_CVODE_BUILD
      "bundled: CVODE of Debian's sundials ${smarm_cvode_version} source, static, built with "
      "${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION} ${CMAKE_C_FLAGS_${build_type}}")
  string(JOIN "" SMARM_CVODE_BUILD ${SMARM_CVODE_BUILD})
else()
  message(FATAL_ERROR "SMARM_CVODE=${SMARM_CVODE}: expected auto, bundled or system")
endif()
message(STATUS "CVODE: ${SMARM_CVODE_BUILD}")
