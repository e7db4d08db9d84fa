# autorot_app_view: the flight view (a session's state as a render_frame, for the replay and the
# window), the live ghost (the planner fed from a flight, its gauge and statistics), the flight
# flown with it (live_replan: sim's, the replay's and the window's debrief's one loop), the H-V
# inset's file, and its diagram from the H-V cache (hv_cache, computed in a child process), the
# command line (hv_source) or the window's background (hv_background: a job runner of its own).
# render/render.h's types only: no GL, no SDL (the cockpit model links it).
add_library(autorot_app_view STATIC flight_view.c hv_inset.c live_ghost.c live_replan.c
  hv_cache.c hv_source.c hv_background.c)
target_include_directories(autorot_app_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_view PUBLIC autorot_app_run autorot_app_job autorot_app_cli
  autorot_optimal autorot_world autorot_files autorot_model PkgConfig::JANSSON)
autorot_warnings(autorot_app_view)
