# autorot_app: what the subcommands share (options, JSON output, pilots and the optimal landing,
# the replay's flight, H-V file and debrief), as a library so that the tests can call it.
add_library(autorot_app STATIC
  cli.c
  output.c
  app_pilot.c
  run_summary.c
  run_io.c
  replay_flight.c
  replay_hv.c
  replay_debrief.c
)
target_include_directories(autorot_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app PUBLIC autorot_pilots autorot_optimal autorot_world
  autorot_files autorot_render autorot_plot autorot_model PkgConfig::JANSSON)
autorot_warnings(autorot_app)

# The autorot executable: command line and subcommands.
add_executable(autorot
  main.c
  cmd_sim.c
  cmd_trim.c
  cmd_curves.c
  cmd_replay.c
  cmd_optimal.c
  cmd_hv.c
)
target_link_libraries(autorot PRIVATE autorot_app)
autorot_warnings(autorot)
