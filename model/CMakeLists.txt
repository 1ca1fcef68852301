# model: the network, losses, training, sampling and its evaluation, effects, checkpoints, ranks; on
# model/data (scenes, windows, formats, futures and their scores, baselines, predictions files: no
# LibTorch). The only target that knows LibTorch; headers under internal/ include it and are for
# model/ and its tests only.
add_subdirectory(data)
modescope_add_library(modescope_model
  numerics.cpp
  provenance.cpp
  model_options.cpp
  edge_descriptor.cpp
  predictor.cpp
  rate_reduction.cpp
  compute_threads.cpp
  evaluate.cpp
  edge_effects.cpp
  sigma_calibration.cpp
  trainer.cpp
  bench.cpp
  distributed/ranks.cpp
  distributed/launch.cpp
  internal/train_step.cpp
  internal/batch.cpp
  internal/edges.cpp
  internal/coding_rate.cpp
  internal/rate_reduction.cpp
  internal/rate_reduction_over_ranks.cpp
  internal/rate_reduction_avx512.cpp
  internal/edge_head.cpp
  internal/mdn.cpp
  internal/lstm_sequence.cpp
  internal/fast_linalg.cpp
  internal/fast_linalg_avx512.cpp
  internal/mode_choice.cpp
  internal/mode_network.cpp
  internal/social_term.cpp
  internal/social_nce.cpp
  internal/social_over_ranks.cpp
)
target_link_libraries(modescope_model PUBLIC modescope_data modescope_base Eigen3::Eigen PRIVATE torch nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_precompile_headers(modescope_model PRIVATE <torch/torch.h>)
# Data-parallel training (distributed/): c10d's Gloo process group (its headers need USE_C10D_GLOO, which
# the torch target defines) has inline parts that need Gloo's own library (libgloo-dev).
find_library(GLOO_LIBRARY gloo REQUIRED)
find_library(GLOG_LIBRARY glog REQUIRED)  # to quiet c10d's own log lines (distributed/ranks.cpp)
target_link_libraries(modescope_model PRIVATE ${GLOO_LIBRARY} ${GLOG_LIBRARY})
# The fused edge head's and the rate reduction's loops are written to vectorise; -fopenmp-simd lets the
# compiler honour their `omp simd` reductions (no OpenMP runtime is linked).
set_source_files_properties(internal/edge_head.cpp internal/rate_reduction.cpp internal/rate_reduction_over_ranks.cpp internal/lstm_sequence.cpp PROPERTIES COMPILE_OPTIONS -fopenmp-simd
  SKIP_UNITY_BUILD_INCLUSION ON)
# Only the *_avx512.cpp files are built for AVX-512, and they include nothing but Eigen; their callers
# check the CPU first (fast_linalg.h).
set_source_files_properties(internal/fast_linalg_avx512.cpp internal/rate_reduction_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;-mfma;-Wno-maybe-uninitialized;-Wno-uninitialized" SKIP_PRECOMPILE_HEADERS ON
  SKIP_UNITY_BUILD_INCLUSION ON)
