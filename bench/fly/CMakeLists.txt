# bench/fly: the cockpit's window loop at 1280x720 (under Xvfb when there is no display).
add_executable(bench_fly bench_fly.c)
target_link_libraries(bench_fly PRIVATE autorot_app_fly autorot_pilots autorot_base PkgConfig::SDL2)
autorot_warnings(bench_fly)
