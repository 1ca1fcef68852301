# Catch2 2.13 tests, a few executables (each LibTorch process costs ~0.65 s to
# start), each registered with CTest once per tag.
add_library(modescope_catch_main STATIC catch_main.cpp)
target_link_libraries(modescope_catch_main PUBLIC Catch2::Catch2)

# base/: the writers and readers every layer uses; no LibTorch, so this process starts at once.
modescope_add_test(test_base
  TAGS base
  SOURCES base/atomic_file_test.cpp base/output_folder_test.cpp base/base64_test.cpp base/column_table_test.cpp
  LIBS modescope_base Eigen3::Eigen)

# model/data: scenes, formats, windows, neighbourhoods, collisions, and the dataset audit on them; no
# LibTorch, so this process starts at once.
modescope_add_test(test_data
  TAGS data audit
  SOURCES model_data/scene_test.cpp model_data/window_test.cpp model_data/neighborhood_test.cpp
          model_data/collisions_test.cpp model_data/formats_test.cpp model_data/train_log_test.cpp
          analysis/audit_test.cpp
  LIBS modescope_audit modescope_data Eigen3::Eigen)

modescope_add_test(test_model
  TAGS model
  SOURCES model/coding_rate_test.cpp model/edge_head_test.cpp model/network_test.cpp model/social_term_test.cpp model/rate_reduction_over_ranks_test.cpp model/single_forecast_test.cpp model/lstm_sequence_test.cpp model/fast_linalg_test.cpp
          model/evaluate_test.cpp model/edge_effects_test.cpp model/forecast_training_test.cpp model/mode_order_test.cpp model/checkpoint_test.cpp 
          model/null_mode_test.cpp model/social_nce_test.cpp model/launch_test.cpp
  LIBS modescope_model torch)
target_precompile_headers(test_model REUSE_FROM modescope_model)
# The library's precompiled header is built as position-independent code (-fPIC, for the Python
# module); an executable that reuses it must be compiled the same way, or gcc ignores it.
set_target_properties(test_model PROPERTIES POSITION_INDEPENDENT_CODE OFF)  # no -fPIE before it
target_compile_options(test_model PRIVATE -fPIC)

modescope_add_test(test_analysis
  TAGS analysis fuzz
  SOURCES analysis/relation_test.cpp analysis/voronoi_test.cpp
          analysis/rule_accuracy_test.cpp analysis/mode_agreement_test.cpp analysis/track_bootstrap_test.cpp
          analysis/interaction_types_test.cpp analysis/mode_order_test.cpp analysis/rate_reduction_check_test.cpp
          analysis/mode_stats_test.cpp analysis/mode_effects_test.cpp analysis/reference_partition_test.cpp analysis/mode_table_test.cpp analysis/mode_gallery_test.cpp
          analysis/mode_consensus_test.cpp analysis/social_share_test.cpp analysis/interval_coverage_test.cpp
          analysis/accuracy_request_test.cpp fuzz/mode_table_fuzz_test.cpp
  LIBS modescope_analysis)

# Seeded mutations of real files through every reader (tests/fuzz/fuzz.h); no LibTorch. The checkpoint
# reader's are in tests/model/checkpoint_test.cpp, the modes table's in test_analysis (analysis's reader).
modescope_add_test(test_fuzz
  TAGS fuzz
  SOURCES fuzz/readers_fuzz_test.cpp
  LIBS modescope_data modescope_renderer)
# No reader may hang on a mutation: the whole entry takes seconds, so five minutes is a hang.
set_tests_properties(test_fuzz:fuzz PROPERTIES TIMEOUT 300)

modescope_add_test(test_renderer
  TAGS renderer
  SOURCES renderer/canvas_test.cpp renderer/homography_fit_test.cpp
  LIBS modescope_renderer)

modescope_add_test(test_viewer
  TAGS viewer
  SOURCES viewer/scene_view_test.cpp viewer/scene_camera_test.cpp viewer/figure_test.cpp viewer/edge_effect_view_test.cpp
  LIBS modescope_viewer torch)

modescope_add_test(test_cli
  TAGS cli modes predictions reliability distributed assets numerics
  SOURCES cli/cli_test.cpp cli/model_cli_test.cpp cli/assets_test.cpp cli/modes_cli_test.cpp cli/reliability_test.cpp cli/scene_cli_test.cpp
          cli/distributed_cli_test.cpp cli/numerics_cli_test.cpp cli/effects_cli_test.cpp cli/predictions_cli_test.cpp
  LIBS modescope_model modescope_renderer torch)
add_dependencies(test_cli modescope)

# The inspector page in headless Chromium (Debian's chromium and python3-selenium); exit 77 where no
# browser can be installed, which CTest reports as skipped.
add_test(NAME browser_inspect COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/inspect_test.py
         $<TARGET_FILE:modescope> ${MODESCOPE_ASSETS_DIR})
set_tests_properties(browser_inspect PROPERTIES SKIP_RETURN_CODE 77)

# The AVX-512 product shares no linkable symbol with the rest of the program (model/internal/fast_linalg.h).
add_test(NAME avx512_symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_avx512_symbols.sh ${CMAKE_BINARY_DIR})

# Golden numbers (tests/golden/golden_test.cpp) on the portable numerical path: its main
# (golden_main.cpp) puts itself on the path before OpenBLAS loads, as `modescope` does.
add_executable(test_golden golden/golden_main.cpp golden/golden_test.cpp)
target_link_libraries(test_golden PRIVATE Catch2::Catch2 modescope_analysis modescope_model torch
  nlohmann_json::nlohmann_json modescope_warnings)
target_compile_definitions(test_golden PRIVATE MODESCOPE_ASSETS_DIR="${MODESCOPE_ASSETS_DIR}"
  MODESCOPE_GOLDEN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.json")
target_precompile_headers(test_golden REUSE_FROM modescope_model)
set_target_properties(test_golden PROPERTIES POSITION_INDEPENDENT_CODE OFF)  # as test_model: the header's settings
target_compile_options(test_golden PRIVATE -fPIC)
add_test(NAME golden COMMAND test_golden "[golden]")

# The Python module (python/) against the command on the same input, with Debian's pytest.
if(TARGET modescope_python)
  add_test(NAME python COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MODESCOPE_BIN=$<TARGET_FILE:modescope>;MODESCOPE_ASSETS=${MODESCOPE_ASSETS_DIR}")
else()
  add_test(NAME python COMMAND sh -c "echo 'python: the module was not built (pybind11-dev missing)'; exit 77")
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The study scripts that decide what ships (scripts/forecast_study_table.py's verdict,
# scripts/ship_best_seed.py's choice), on made-up measurements; Debian's pytest, no build needed.
add_test(NAME scripts COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(scripts PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# The install layout and the .deb (cmake/install.cmake), run from a staged prefix outside the tree.
add_test(NAME install COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/install)
set_tests_properties(install PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MODESCOPE_BUILD_DIR=${CMAKE_BINARY_DIR}")
# The study engines (scripts/study.sh on GNU parallel, scripts/study.slurm) running short trainings of the
# built binary: a killed job resumes from its checkpoint.
add_test(NAME study COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/study)
set_tests_properties(study PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MODESCOPE=$<TARGET_FILE:modescope>")
