# core: receptive-field maps and links, configuration, run output, progress. The bottom layer.
ontogeny_library(ontogeny_core
  SOURCES check.cc config.cc exact_json.cc field_map.cc keys.cc profile.cc progress.cc
    rng_state.cc run_folder.cc sparse_field_map.cc stage_controller.cc stats.cc video_encoder.cc
  PUBLIC_LIBS Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)

add_subdirectory(tests)
