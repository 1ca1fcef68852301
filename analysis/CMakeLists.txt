# analysis: dataset audit, per-edge mode tables, relation indicators,
# scenario and mode-shift statistics, neighbourhoods. Eigen for the numbers.
# The dataset audit needs no network: its own target on model/data alone, so that `audit`'s tests and
# anything else that only audits link no LibTorch.
modescope_add_library(modescope_audit
  audit.cpp
  audit_format.cpp
)
target_link_libraries(modescope_audit PUBLIC modescope_data PRIVATE nlohmann_json::nlohmann_json)

modescope_add_library(modescope_analysis
  frame_modes.cpp
  frame_content.cpp
  neighborhood.cpp
  html.cpp
  accuracy_table.cpp
  social_share.cpp
  edges_that_matter.cpp
  agreement_table.cpp
  agreement_request.cpp
  neighborhood_compare.cpp
  rule_accuracy.cpp
  relation.cpp
  mode_table.cpp
  mode_table_columns.cpp
  mode_stats.cpp
  mode_agreement.cpp
  mode_consensus.cpp
  mode_order.cpp
  track_bootstrap.cpp
  cluster_bootstrap.cpp
  mode_effects.cpp
  effect_table_columns.cpp
  mode_outcomes.cpp
  interaction_types.cpp
  shared_edges.cpp
  mode_gallery.cpp
  rate_reduction_check.cpp
  reference_partition.cpp
)
add_subdirectory(voronoi)
target_link_libraries(modescope_analysis PUBLIC modescope_audit modescope_model modescope_voronoi Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
