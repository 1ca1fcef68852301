# analysis: dataset audit, per-edge mode tables, relation indicators,
# scenario and mode-shift statistics, neighbourhoods. Eigen for the numbers.
modescope_add_library(modescope_analysis
  audit.cpp
  audit_format.cpp
  frame_modes.cpp
  frame_content.cpp
  neighborhood.cpp
  html.cpp
  accuracy_table.cpp
  social_share.cpp
  edges_that_matter.cpp
  agreement_table.cpp
  neighborhood_compare.cpp
  rule_accuracy.cpp
  relation.cpp
  mode_table.cpp
  mode_stats.cpp
  mode_agreement.cpp
  mode_consensus.cpp
  mode_order.cpp
  track_bootstrap.cpp
  cluster_bootstrap.cpp
  mode_effects.cpp
  mode_outcomes.cpp
  interaction_types.cpp
  shared_edges.cpp
  mode_gallery.cpp
  rate_reduction_check.cpp
  reference_partition.cpp
)
add_subdirectory(voronoi)
target_link_libraries(modescope_analysis PUBLIC modescope_model modescope_voronoi Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS})
