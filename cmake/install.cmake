# The install layout and the Debian package, in one place (README, "Install").
#   cmake --install build [--prefix P]      (DESTDIR honoured) installs
#     P/bin/modescope
#     P/lib/python3.X/dist-packages/modescope/   the Python package, where Debian's /usr/bin/python3 looks
#                                                for P = /usr and P = /usr/local
#     P/share/modescope/                         the shipped models, ETH/UCY data, scene images, the
#                                                inspector's page; found by the binary and the module from
#                                                where they are (viewer/commands.cpp, AssetsDir)
#   cpack -G DEB (in build/) builds modescope_VERSION_amd64.deb, prefix /usr.
include(GNUInstallDirs)
install(TARGETS modescope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The study's checkpoints (assets/models/study/) stay in the source tree: they are records, not models to use.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/modescope
        PATTERN "study" EXCLUDE)
if(TARGET modescope_python)  # MODESCOPE_PYTHON_DIR: python/CMakeLists.txt
  install(TARGETS modescope_python LIBRARY DESTINATION ${MODESCOPE_PYTHON_DIR})
  install(FILES ${PROJECT_SOURCE_DIR}/python/modescope/__init__.py DESTINATION ${MODESCOPE_PYTHON_DIR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME modescope)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "modescope developers <modescope@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "learn, compute and show pedestrian interaction modes")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # modescope_VERSION_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The Debian 12 runtime packages of the libraries the binary and the module link (readelf NEEDED), the
# font the renderer draws with, OpenBLAS (else reference BLAS, 7x slower) and the module's numpy.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libtorch1.13, libgoogle-glog0v6, libopenblas0-pthread, libopencv-core406, libopencv-imgproc406, \
libopencv-imgcodecs406, libopencv-videoio406, libopencv-calib3d406, libosmesa6, libcairo2, libfreetype6, \
fonts-dejavu-core, libgmp10, libssl3, libstdc++6, python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
include(CPack)
