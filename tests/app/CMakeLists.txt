autorot_test(test_cli SOURCES test_cli.c LIBS PkgConfig::JANSSON)
set_property(TEST test_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_cli autorot)

# Recordings and autorot replay through the executable (two optimizer solves: about 5 s; and two
# flights of the live optimal pilot at the knee, about 40 re-plans each: 203 s in all
# RelWithDebInfo at load average 15 on the 2 cores).
autorot_test(test_replay_cli SOURCES test_replay_cli.c LIBS autorot_render PkgConfig::JANSSON
  TIMEOUT 600)
set_property(TEST test_replay_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_replay_cli autorot)

# Issue 15's bad inputs and honest outputs through the executable (no optimizer solve).
autorot_test(test_reliability_cli SOURCES test_reliability_cli.c LIBS autorot_files
  PkgConfig::JANSSON TIMEOUT 300)
set_property(TEST test_reliability_cli APPEND PROPERTY ENVIRONMENT
  "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_reliability_cli autorot)

# Fault injection on the write paths through the executable: a file-size limit (full disk),
# kill -9 in a replay, two replays into one directory, a killed sim's temporary (about 20 s).
autorot_test(test_write_faults SOURCES test_write_faults.c LIBS PkgConfig::JANSSON TIMEOUT 300)
set_property(TEST test_write_faults APPEND PROPERTY ENVIRONMENT
  "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_write_faults autorot)

# autorot debrief through the executable: a recording and two pilots against one optimal
# landing (one solve, about 0.5 s), and bad input exiting 2 before any solve.
autorot_test(test_debrief_cli SOURCES test_debrief_cli.c LIBS PkgConfig::JANSSON
  PkgConfig::CAIRO TIMEOUT 300)
set_property(TEST test_debrief_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_debrief_cli autorot)

# A sample of the bad-input sweep through the executable (every 97th case of about 2900: the
# shipped files' fields mutated, bad option values; about 15 s). scripts/badinputs runs them all.
autorot_test(test_bad_inputs SOURCES test_bad_inputs.c LIBS PkgConfig::JANSSON TIMEOUT 300)
set_property(TEST test_bad_inputs APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_bad_inputs autorot)

# replay/sim --live-ghost through the executable: two replays and a sim of the default
# scenario with the deterministic planner, byte for byte the same (about 25 s of processor time
# in release; under ASan at a load of 15 on 2 cores it took over 400 s).
autorot_test(test_live_ghost_cli SOURCES test_live_ghost_cli.c LIBS PkgConfig::JANSSON TIMEOUT 900
  ARGS -crash_flights_name_the_loss_before_the_impact)
set_property(TEST test_live_ghost_cli APPEND PROPERTY ENVIRONMENT
  "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_live_ghost_cli autorot)
# Label "heavy": scripts/test's ASan+UBSan stage leaves it to the release build (143 s there;
# the live ghost's code runs under ASan in test_live_ghost and test_fly's flight).
set_property(TEST test_live_ghost_cli APPEND PROPERTY LABELS heavy)
# sim --live-ghost over five flights that crash (the dive, the late flare, the lever held, the
# flight-test pilot late, the R22): no failed plan, the loss named before the impact. Heavy
# too (the elastic landing problem's code runs under ASan in test_gauge).
autorot_test_entry(test_live_ghost_crashes test_live_ghost_cli TIMEOUT 900
  ARGS crash_flights_name_the_loss_before_the_impact)
set_property(TEST test_live_ghost_crashes APPEND PROPERTY ENVIRONMENT
  "AUTOROT_BIN=$<TARGET_FILE:autorot>")
set_property(TEST test_live_ghost_crashes APPEND PROPERTY LABELS heavy)

# The syllabi and the grade through the executable and the lesson library: every lesson file
# of both helicopters loads and sources its numbers, the list grouped by helicopter, bad lessons
# exit 2, the reference pilots' grades (the S-58's and the R22's rows), a lesson's recording
# graded headless to the replay's grade byte for byte, a format 2 recording replayed
# (flight-test and hold pilots, and the optimal pilot's 3 ft hovering autorotations: one solve
# each; a few seconds).
autorot_test(test_lessons_cli SOURCES test_lessons_cli.c LIBS autorot_app_lesson autorot_logbook
  PkgConfig::JANSSON TIMEOUT 300 ARGS -grade_the_r22_optimal_pilot)
# The optimal pilot's rows of the R22's table: three lessons flown by the live planner (about
# 35 s of processor time in release). Label "heavy": the live optimal pilot's grading runs in
# test_lessons_cli's hovering autorotations, under ASan too.
autorot_test_entry(test_lessons_cli_r22_optimal test_lessons_cli TIMEOUT 600
  ARGS grade_the_r22_optimal_pilot)
set_property(TEST test_lessons_cli_r22_optimal APPEND PROPERTY LABELS heavy)
foreach(t test_lessons_cli test_lessons_cli_r22_optimal)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
endforeach()
add_dependencies(test_lessons_cli autorot)

# autorot logbook through the executable: import, list, show (figures remade: one ghost solve),
# progress, export, replay (one ghost solve), the HTML report in headless Chromium (Debian's
# chromium: one start for the DOM, one for the screenshot), and bad places (about 20 s).
autorot_test(test_logbook_cli SOURCES test_logbook_cli.c LIBS autorot_render PkgConfig::JANSSON
  TIMEOUT 400)
set_property(TEST test_logbook_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_logbook_cli autorot)

# The H-V cache (app/view/hv_cache.h): its logic against tests/app/fake_hv.sh (milliseconds), a
# real coarse diagram through the executable (about 2.5 s of processor time in release), and
# replay and debrief reading a seeded cache (two debriefs' solves, a few seconds). The cancel
# from a worker thread and the window's background (hv_background.h: its own runner) are their
# own entry of the same source, labelled "threads" (so that ThreadSanitizer's build makes it
# without the autorot executable).
autorot_test(test_hv_cache SOURCES test_hv_cache.c LIBS autorot_app_view PkgConfig::JANSSON
  TIMEOUT 600 ARGS -cancelled_from_another_thread -the_background_computes_cancels_and_moves_on)
set_property(TEST test_hv_cache APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_hv_cache autorot)
autorot_test(test_hv_cache_thread SOURCES test_hv_cache.c LIBS autorot_app_view PkgConfig::JANSSON
  TIMEOUT 120 ARGS cancelled_from_another_thread the_background_computes_cancels_and_moves_on)
set_property(TEST test_hv_cache_thread APPEND PROPERTY LABELS threads)
add_dependencies(autorot_threaded_tests test_hv_cache_thread)

# Names to paths (app/cli/cli_find.h) over data roots made in a temporary directory.
autorot_test(test_cli_find SOURCES test_cli_find.c LIBS autorot_app_cli)
