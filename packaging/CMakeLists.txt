# Installation (cmake --install) and the Debian package (cpack -G DEB, packaging/build-deb.sh).
# Layout, under the prefix (/usr for the package):
#   bin/smarm, bin/smarm-workbench
#   lib/<multiarch>/smarm/libsmarm_figures.so    the figure plug-in smarm loads (private)
#   share/smarm/presets/*.json                   the presets (also built in)
#   share/applications, share/metainfo, share/icons/hicolor/…, share/man/man1
#   share/doc/smarm/                              README, docs, copyright, changelog
#   lib/python3/dist-packages/smarm.cpython-3X-<multiarch>.so, smarm.pyi   the Python module
include(GNUInstallDirs)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/smarm/presets
        FILES_MATCHING PATTERN "*.json")

# Man pages and the changelog, compressed as Debian wants them (gzip -9n: no timestamp).
find_program(GZIP gzip REQUIRED)
set(generated ${CMAKE_CURRENT_BINARY_DIR})
set(compressed)
foreach(page smarm.1 smarm-workbench.1)
  add_custom_command(OUTPUT ${generated}/${page}.gz
                     COMMAND ${GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/${page} > ${generated}/${page}.gz
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${page} VERBATIM)
  list(APPEND compressed ${generated}/${page}.gz)
endforeach()
add_custom_command(OUTPUT ${generated}/changelog.gz
                   COMMAND ${GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog > ${generated}/changelog.gz
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/changelog VERBATIM)
list(APPEND compressed ${generated}/changelog.gz)
add_custom_target(smarm_packaging_files ALL DEPENDS ${compressed})
install(FILES ${generated}/smarm.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The job-array script of README.md's "A 10,000-run study on a Slurm cluster".
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep.sbatch
        DESTINATION ${CMAKE_INSTALL_DATADIR}/smarm/slurm)

set(doc ${CMAKE_INSTALL_DATADIR}/doc/smarm)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/model.md
              ${PROJECT_SOURCE_DIR}/docs/paper.md ${PROJECT_SOURCE_DIR}/docs/architecture.md
              ${PROJECT_SOURCE_DIR}/docs/lessons.md ${PROJECT_SOURCE_DIR}/docs/recording.md
              ${PROJECT_SOURCE_DIR}/docs/performance.md ${PROJECT_SOURCE_DIR}/docs/identification.md
              ${PROJECT_SOURCE_DIR}/docs/python.md ${PROJECT_SOURCE_DIR}/docs/rig.md
        DESTINATION ${doc})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${doc})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/debian/copyright ${generated}/changelog.gz
        DESTINATION ${doc})

if(SMARM_BUILD_GUI)
  install(FILES ${generated}/smarm-workbench.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES org.smarm.Workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES org.smarm.Workbench.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  # The icon: the SVG, and PNGs rendered from it by a small Qt tool.
  add_executable(smarm_render_icon render_icon.cpp)
  target_link_libraries(smarm_render_icon PRIVATE Qt5::Svg Qt5::Gui smarm_warnings)
  set(icons)
  foreach(size 16 32 48 64 128 256)
    set(png ${generated}/icons/${size}x${size}/org.smarm.Workbench.png)
    add_custom_command(OUTPUT ${png}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}/icons/${size}x${size}
                       COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                               $<TARGET_FILE:smarm_render_icon> ${PROJECT_SOURCE_DIR}/resources/icons/smarm.svg ${png} ${size}
                       DEPENDS smarm_render_icon ${PROJECT_SOURCE_DIR}/resources/icons/smarm.svg VERBATIM)
    list(APPEND icons ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(smarm_icons ALL DEPENDS ${icons})
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/smarm.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
          RENAME org.smarm.Workbench.svg)
endif()

# The Debian package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME smarm)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The SMArm Workbench developers")
set(CPACK_PACKAGE_CONTACT "SMArm Workbench developers <smarm-workbench@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulate, teach and tune the control of an SMA-actuated arm")
# The extended description; CPack indents it and puts the summary above. Its lines stay
# under Debian's 80 columns (lintian: extended-description-line-too-long): the CVODE build
# line is broken after its kind and before its compiler.
string(REPLACE ": " ":\n" smarm_cvode_lines "${SMARM_CVODE_BUILD}")
string(REPLACE ", built with " ",\nbuilt with " smarm_cvode_lines "${smarm_cvode_lines}")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "SMArm Workbench simulates a one-joint robot arm pulled by a shape-memory-alloy
wire, heated by a voltage and cooled only by air, with the strong temperature
hysteresis of its phase transformation, and the adaptive controller of the
paper Adaptive Control of Robotic arm with Hysteretic Joint.

smarm-workbench shows it live: a 3D view of the arm, plots of angle, voltage,
temperature and martensite fraction, and controls applied while it runs.
smarm runs it headless for scripts, sweeps, CSV logs and the paper's figures.

The solver is SUNDIALS' CVODE, ${smarm_cvode_lines}.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://smarm-workbench.github.io/")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module (python/): built for Debian's Python of this release, whose ABI its file
# name carries (smarm.cpython-311-…so), and NumPy, which it imports at run time. dpkg-shlibdeps
# adds the C++ runtime; a module links no libpython, so it cannot find these.
if(SMARM_PYTHON)
  math(EXPR next_minor "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~), python3 (<< ${Python_VERSION_MAJOR}.${next_minor}), python3-numpy")
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_FILE_NAME "smarm_${PROJECT_VERSION}")
include(CPack)
