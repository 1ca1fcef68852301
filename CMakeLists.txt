# modescope: learn, compute and show pedestrian interaction modes.
#
# One library per folder; dependencies run one way only:
#   viewer -> analysis -> model -> model/data -> base   (model is the only place that knows LibTorch;
#                                                        model/data, scenes to scores, knows none)
#   viewer -> renderer -> base            (renderer knows no model and no LibTorch)
# base (errors, atomic files and folders, reading files, digests) is under every layer.
cmake_minimum_required(VERSION 3.25)
project(modescope VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every library of the design card, from Debian's packages only.
find_package(Torch REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(cxxopts 3 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Position-independent code everywhere: the Python module (python/) links the same static libraries
# as the command, into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(cmake/modescope_helpers.cmake)

add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(analysis)
add_subdirectory(renderer)
add_subdirectory(viewer)
add_subdirectory(python)
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
