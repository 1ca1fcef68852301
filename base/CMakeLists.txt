# base: what every layer uses and nothing else: the error type and its checks, atomic
# output files and folders (one implementation, with the test hooks), reading a whole
# file, the SHA-256 digest and Base64, the column tables every output file is made from and the
# name tables of enum options. Knows no model, no LibTorch, no drawing.
modescope_add_library(modescope_base
  atomic_file.cpp
  output_folder.cpp
  read_file.cpp
  digest.cpp
  base64.cpp
  column_table.cpp
  name_table.cpp
  build_info.cpp
)
target_link_libraries(modescope_base PRIVATE OpenSSL::Crypto)
# The commit and its dirty flag, regenerated at every build (cmake/git_version.cmake writes the
# header only when they change); the compiler and flags are the configuration's.
set(git_version_h "${CMAKE_BINARY_DIR}/generated/git_version.h")
add_custom_target(modescope_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${git_version_h} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${git_version_h} COMMENT "" VERBATIM)
add_dependencies(modescope_base modescope_git_version)
target_include_directories(modescope_base PRIVATE "${CMAKE_BINARY_DIR}/generated")
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set_source_files_properties(build_info.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON COMPILE_DEFINITIONS
  "MODESCOPE_VERSION=\"${PROJECT_VERSION}\";MODESCOPE_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";MODESCOPE_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}\";MODESCOPE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
