# model: data loading and windows, the network, losses, training, sampling,
# evaluation, baselines, checkpoints. The only target that knows LibTorch.
modescope_add_library(modescope_model
  atomic_file.cpp
  scene.cpp
  window.cpp
)
target_link_libraries(modescope_model PUBLIC Eigen3::Eigen PRIVATE torch)
target_precompile_headers(modescope_model PRIVATE <torch/torch.h>)
