# The threaded code's tests: parallel_for and the optimizer's node threads, the frame writer's
# workers, the planner's thread, the window's background jobs and the logbook's writer thread.
# Labelled "threads": scripts/test builds only these (target autorot_threaded_tests) with
# ThreadSanitizer (-DAUTOROT_SANITIZE=thread) and runs ctest -L threads; the other builds run
# them as ordinary tests.
set(threaded_tests test_parallel test_frame_writer test_planner test_logbook_writer test_job)
autorot_test(test_parallel SOURCES test_parallel.c LIBS autorot_optimal TIMEOUT 300)
autorot_test(test_frame_writer SOURCES test_frame_writer.c LIBS autorot_render TIMEOUT 120)
target_compile_definitions(test_frame_writer PRIVATE _POSIX_C_SOURCE=200809L) # mkdtemp, dirent
autorot_test(test_planner SOURCES test_planner.c LIBS autorot_optimal autorot_pilots TIMEOUT 600)
# The window's logbook thread (logbook/logbook_writer.h), on a real SQLite file (about 1 s).
autorot_test(test_logbook_writer SOURCES test_logbook_writer.c LIBS autorot_logbook TIMEOUT 120)
autorot_test(test_job SOURCES test_job.c LIBS autorot_app_job TIMEOUT 60)
foreach(t ${threaded_tests})
  set_property(TEST ${t} APPEND PROPERTY LABELS threads)
endforeach()
add_custom_target(autorot_threaded_tests DEPENDS ${threaded_tests})
