# base: what every layer uses and nothing else: the error type and its checks, atomic
# output files and folders (one implementation, with the test hooks), reading a whole
# file, the SHA-256 digest and Base64. Knows no model, no LibTorch, no drawing.
modescope_add_library(modescope_base
  atomic_file.cpp
  output_folder.cpp
  read_file.cpp
  digest.cpp
  base64.cpp
)
target_link_libraries(modescope_base PRIVATE OpenSSL::Crypto)
