# app/: the autorot executable. Thin cmd_*.c entry points here; the rooms they use below, each
# its own library (dependencies point down the list):
#   cli/     options and JSON output
#   run/     what a headless run shares: the --pilot choice, the optimal landing, run files
#   view/    the flight view (a session's state as a render_frame) and the H-V inset file
#   debrief/ the debrief: the time-history figure, the flare measured and compared, the measures
#   lesson/  the syllabus's lessons: files, names, the grade and the callouts
#   replay/  the replay's flight sampled into frames, and the frame loop
#   logbook/ the logbook's views: the progress figure, the instructor's HTML report
#   fly/     the trainee's cockpit: the real-time window loop, its screens, the logbook
#   sweep/   one H-V condition (autorot hv's), the sweep plan, its executors and the family
foreach(room cli run view debrief lesson replay logbook fly sweep)
  add_subdirectory(${room})
endforeach()

# Everything the subcommands share, for the executable and the tests.
add_library(autorot_app INTERFACE)
target_link_libraries(autorot_app INTERFACE autorot_app_cli autorot_app_run autorot_app_view
  autorot_app_debrief autorot_app_lesson autorot_app_replay autorot_app_sweep)

# The autorot executable: command line and subcommands.
add_executable(autorot
  main.c
  cmd_sim.c
  cmd_trim.c
  cmd_curves.c
  cmd_replay.c
  cmd_optimal.c
  cmd_hv.c
  cmd_debrief.c
  cmd_fly.c
  cmd_lessons.c
  cmd_grade.c
  cmd_logbook.c
  cmd_list.c
  cmd_sweep.c
)
target_link_libraries(autorot PRIVATE autorot_app autorot_app_fly autorot_app_logbook)
autorot_warnings(autorot)
