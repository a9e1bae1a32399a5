cmake_minimum_required(VERSION 3.25)
project(SMArmWorkbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Simulate, teach and tune the adaptive control of an SMA-actuated arm")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(SMARM_BUILD_GUI "Build the desktop workbench (Qt 5, Qwt, OpenSceneGraph)" ON)
option(SMARM_BUILD_TESTS "Build the test suite" ON)
option(SMARM_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(SMARM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
set(SMARM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
option(SMARM_FUZZ "Build the libFuzzer targets (needs clang; implies address,undefined)" OFF)
# The Python module (python/, docs/python.md): on where Debian's pybind11 is installed. Always
# built for this interpreter, Debian's, not the first python3 on the PATH (a pyenv's, whose
# NumPy and pybind11 are not Debian's).
set(SMARM_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
# Python first, pinned: pybind11's CMake package then binds to it, not to a PATH search.
set(Python_EXECUTABLE ${SMARM_PYTHON_EXECUTABLE})
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
# Not under the sanitizers: their runtime must be the first library of the process, and
# /usr/bin/python3 is not built with it (.ci/run's ASan build leaves the module out).
if(Python_FOUND AND pybind11_FOUND AND NOT SMARM_SANITIZE AND NOT SMARM_FUZZ)
  set(smarm_python_default ON)
else()
  set(smarm_python_default OFF)
endif()
option(SMARM_PYTHON "Build the Python module smarm (pybind11, NumPy)" ${smarm_python_default})

# Every target of ours gets the same warnings through this interface library.
add_library(smarm_warnings INTERFACE)
target_compile_options(smarm_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SMARM_WARNINGS_AS_ERRORS)
  target_compile_options(smarm_warnings INTERFACE -Werror)
endif()
if(SMARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SMARM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  set(SMARM_SANITIZE "address,undefined")
  target_compile_options(smarm_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(SMARM_SANITIZE)
  # A sanitizer report is a failure, not a line in a log.
  target_compile_options(smarm_warnings INTERFACE -fsanitize=${SMARM_SANITIZE}
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(smarm_warnings INTERFACE -fsanitize=${SMARM_SANITIZE})
endif()

# Where the figure plug-in is installed: a private folder in the multiarch library folder,
# as Debian keeps private libraries (and where ldconfig does not look).
include(GNUInstallDirs)
set(SMARM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/smarm)
if(CMAKE_LIBRARY_ARCHITECTURE AND NOT CMAKE_INSTALL_LIBDIR MATCHES "${CMAKE_LIBRARY_ARCHITECTURE}")
  set(SMARM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/${CMAKE_LIBRARY_ARCHITECTURE}/smarm)
endif()

include(Cvode)  # SUNDIALS::cvode …, built here optimised or Debian's (cmake/Cvode.cmake)
# The FMU's binary (app/fmu, docs/fmu.md) links CVODE statically to need nothing beyond glibc:
# only with the bundled CVODE (Debian's libsundials is shared), and not under the sanitizers,
# whose runtime would have to be the importer's first library (as for the Python module).
if(smarm_cvode_mode STREQUAL "bundled" AND NOT SMARM_SANITIZE AND NOT SMARM_FUZZ)
  set(smarm_fmu_default ON)
else()
  set(smarm_fmu_default OFF)
endif()
option(SMARM_FMU "Build the FMU binary for `smarm fmu` (needs the bundled CVODE)" ${smarm_fmu_default})
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
# `smarm fmu` deflates the FMU's files (app/smarm/zip_archive.cpp).
find_package(ZLIB REQUIRED)
# The fit's optimiser (docs/identification.md says why this one).
find_package(Ceres 2.1 REQUIRED)

if(SMARM_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg OpenGL Test SerialPort)
  find_package(Qwt 6.1 REQUIRED)
  find_package(OpenGL REQUIRED)
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil osgText)
  # Recordings (ui/media/video_encoder.hpp): FFmpeg's libraries, which have no CMake package.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
endif()

# The layers (cmake/Layers.cmake, docs/architecture.md), checked before anything compiles.
include(Layers)
add_custom_target(smarm_layer_check
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
  COMMENT "Checking that every include follows the layers"
  VERBATIM)

add_subdirectory(core)
if(SMARM_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(SMARM_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(packaging)

if(SMARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# The rig's firmware, when avr-gcc is installed (docs/rig.md).
add_subdirectory(firmware)

if(SMARM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
