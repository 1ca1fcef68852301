# python: `import modescope` (pybind11, numpy arrays in and out), bindings that mirror the rooms
# (bind_data: files and windows; bind_model: the model; bind_analysis: scores and audits;
# bind_views: drawings) with no logic of their own: every call is the C++ the CLI calls.
# Built into build/python/ (PYTHONPATH=build/python); where Debian's pybind11-dev is missing the
# module is not built and its tests say they are skipped.
set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy and pytest (not the one on PATH)
find_package(Python3 3.11 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "python: pybind11-dev or python3-dev not found; the module is not built")
  return()
endif()
# NO_EXTRAS: no link-time optimisation of the static libraries it links (minutes, and the CLI's own
# code would then differ from the module's).
pybind11_add_module(modescope_python MODULE NO_EXTRAS
  module.cpp bind_data.cpp bind_model.cpp bind_analysis.cpp bind_views.cpp)
set_target_properties(modescope_python PROPERTIES OUTPUT_NAME _modescope
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/modescope
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(modescope_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(modescope_python PRIVATE modescope_viewer nlohmann_json::nlohmann_json modescope_warnings)
target_compile_definitions(modescope_python PRIVATE MODESCOPE_ASSETS_DIR="${MODESCOPE_ASSETS_DIR}")
# The package around the extension: its __init__.py only re-exports it.
add_custom_command(TARGET modescope_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/modescope/__init__.py
          ${CMAKE_BINARY_DIR}/python/modescope/__init__.py)
# Where cmake/install.cmake puts the package: Debian's python3 looks in lib/python3.X/dist-packages under
# both /usr and /usr/local.
set(MODESCOPE_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/modescope PARENT_SCOPE)
