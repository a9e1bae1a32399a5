# Finds Qwt 6.1 for Qt 5 (Debian's libqwt-qt5-dev ships no CMake config, and its pkg-config
# file names Qt modules that are not installed). Defines the imported target Qwt::Qwt.
find_path(Qwt_INCLUDE_DIR qwt_global.h PATH_SUFFIXES qwt qwt-qt5)
find_library(Qwt_LIBRARY NAMES qwt-qt5 qwt)
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
       REGEX "^#define[ \t]+QWT_VERSION_STR[ \t]+\"[0-9.]+\"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
                                  VERSION_VAR Qwt_VERSION)
# Qwt 6.1 declares a destructor as `~QwtSeriesStore<T>()`, which C++20 forbids (DR 2237)
# and g++ 12 rejects. The headers include each other with quotes, so the fix is a copy of
# the whole header folder in the build tree with that one line corrected.
set(Qwt_USE_INCLUDE_DIR "${Qwt_INCLUDE_DIR}")
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_series_store.h")
  file(READ "${Qwt_INCLUDE_DIR}/qwt_series_store.h" _qwt_store)
  if(_qwt_store MATCHES "~QwtSeriesStore<T>\\(\\)")
    set(Qwt_USE_INCLUDE_DIR "${CMAKE_BINARY_DIR}/qwt-cxx20/qwt")
    file(GLOB _qwt_headers "${Qwt_INCLUDE_DIR}/*.h")
    file(COPY ${_qwt_headers} DESTINATION "${Qwt_USE_INCLUDE_DIR}")
    string(REPLACE "~QwtSeriesStore<T>()" "~QwtSeriesStore()" _qwt_store "${_qwt_store}")
    file(WRITE "${Qwt_USE_INCLUDE_DIR}/qwt_series_store.h" "${_qwt_store}")
  endif()
endif()

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt UNKNOWN IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_USE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "Qt5::Widgets;Qt5::Svg;Qt5::OpenGL")
endif()
mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
