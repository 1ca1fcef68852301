# viewer: the `modescope` command; composes views from analysis, model and renderer.
modescope_add_library(modescope_viewer
  commands.cpp
  numerics_flag.cpp
  command_help.cpp
  command_audit.cpp
  command_train.cpp
  command_eval.cpp
  command_calibrate.cpp
  command_sample.cpp
  sample_output.cpp
  command_bench.cpp
  model_flags.cpp
  scene_flags.cpp
  scene_view.cpp
  scene_camera.cpp
  command_render.cpp
  command_video.cpp
  command_sheet.cpp
  view_flags.cpp
  command_modes.cpp
  mode_flags.cpp
  mode_table_file.cpp
  command_stats.cpp
  stats_job.cpp
  command_neighborhoods.cpp
  stats_charts.cpp
  command_report.cpp
  report.cpp
  inspector.cpp
  command_inspect.cpp
  command_agree.cpp
  command_rate_check.cpp
  command_effects.cpp
  effects_figure.cpp
  command_order_modes.cpp
  command_gallery.cpp
  gallery.cpp
  interrupt.cpp
  progress.cpp
  command_convert.cpp
  command_calibrate_scene.cpp
  command_info.cpp
)
target_link_libraries(modescope_viewer PUBLIC modescope_analysis modescope_renderer cxxopts::cxxopts PRIVATE nlohmann_json::nlohmann_json)

add_executable(modescope main.cpp)
target_link_libraries(modescope PRIVATE modescope_viewer modescope_warnings)
