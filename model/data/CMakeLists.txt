# model/data: what a predictor reads and writes, with no LibTorch: scenes and their file formats,
# windows, neighbourhood rules, futures and their scores, collisions, the baselines, predictions files.
# The network (the rest of model/) stands on it; the audit, the readers and their tests need only it.
modescope_add_library(modescope_data
  scene.cpp
  formats/fields.cpp
  formats/trajectory_file.cpp
  formats/text_format.cpp
  formats/obsmat_format.cpp
  formats/csv_format.cpp
  formats/ndjson_format.cpp
  formats/vsp_format.cpp
  window.cpp
  neighborhood.cpp
  futures.cpp
  shipped_sets.cpp
  train_log.cpp
  metrics.cpp
  collisions.cpp
  baselines.cpp
  predictions/predictions.cpp
  predictions/predictions_csv.cpp
  predictions/predictions_ndjson.cpp
)
target_link_libraries(modescope_data PUBLIC modescope_base Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
