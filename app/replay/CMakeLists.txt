# autorot_app_replay: the replay's flight sampled into frames, the headless frame loop, the
# soundtrack (audio/'s synthesis, no SDL) and the frames directory (one replay, or marked
# incomplete; locked against a second).
add_library(autorot_app_replay STATIC replay_flight.c replay_frames.c replay_audio.c replay_dir.c)
target_include_directories(autorot_app_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_replay PUBLIC autorot_app_view autorot_app_run autorot_render
  autorot_audio autorot_world autorot_model)
autorot_warnings(autorot_app_replay)
