# Helpers so every target is declared the same way.

# Warnings for our own code; sanitizers in Debug builds.
add_library(modescope_warnings INTERFACE)
target_compile_options(modescope_warnings INTERFACE -Wall -Wextra -Wshadow
  $<$<CONFIG:Debug>:-fsanitize=address,undefined -fno-omit-frame-pointer>)
target_link_options(modescope_warnings INTERFACE $<$<CONFIG:Debug>:-fsanitize=address,undefined>)

# Where the shipped assets (data, models, fonts) live; the binary's defaults point here.
set(MODESCOPE_ASSETS_DIR "${PROJECT_SOURCE_DIR}/assets")

# modescope_add_library(NAME SOURCES ...): a static library whose headers are
# included as "folder/file.h" from the repository root.
function(modescope_add_library name)
  add_library(${name} STATIC ${ARGN})
  # Batches of 8 files in one translation unit: the heavy headers (LibTorch, OpenCV, CGAL) are parsed
  # and their templates instantiated once per batch instead of once per file (docs/BENCHMARKS.md, CI).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if("torch" IN_LIST T_LIBS)
    # LibTorch's glog defines CHECK too; whichever header comes last wins. In a unity file a later
    # source's LibTorch include would replace Catch's CHECK with glog's (which aborts instead of
    # reporting), so LibTorch comes first in every batch and Catch's CHECK after it.
    set_target_properties(${name} PROPERTIES UNITY_BUILD_CODE_BEFORE_INCLUDE "#include <torch/torch.h>")
  endif()
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE modescope_warnings)
  target_compile_definitions(${name} PRIVATE MODESCOPE_ASSETS_DIR="${MODESCOPE_ASSETS_DIR}")
endfunction()

# modescope_add_test(NAME TAGS tag... SOURCES file... LIBS lib...): one Catch2
# executable, registered with CTest once per tag so a few processes run all
# cases (each LibTorch process costs ~0.65 s to start).
function(modescope_add_test name)
  cmake_parse_arguments(T "" "" "TAGS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if("torch" IN_LIST T_LIBS)
    # LibTorch's glog defines CHECK too; whichever header comes last wins. In a unity file a later
    # source's LibTorch include would replace Catch's CHECK with glog's (which aborts instead of
    # reporting), so LibTorch comes first in every batch and Catch's CHECK after it.
    set_target_properties(${name} PROPERTIES UNITY_BUILD_CODE_BEFORE_INCLUDE "#include <torch/torch.h>")
  endif()
  target_link_libraries(${name} PRIVATE modescope_catch_main ${T_LIBS} modescope_warnings)
  target_compile_definitions(${name} PRIVATE
    MODESCOPE_ASSETS_DIR="${MODESCOPE_ASSETS_DIR}"
    MODESCOPE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    MODESCOPE_BINARY="$<TARGET_FILE:modescope>")
  foreach(tag IN LISTS T_TAGS)
    add_test(NAME ${name}:${tag} COMMAND ${name} "[${tag}]")
  endforeach()
endfunction()
