# bench/logbook: the logbook with 10,000 flights (list, progress, insert) and the window's calls.
add_executable(bench_logbook bench_logbook.c)
target_link_libraries(bench_logbook PRIVATE autorot_app_fly autorot_logbook autorot_base)
autorot_warnings(bench_logbook)
