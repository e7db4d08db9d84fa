# bench/sweep: the H-V family of a sweep plan, serial, on the local pool and on a single-node
# Slurm (run from the source tree's root: it runs the autorot executable it was built with).
add_executable(bench_sweep bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE autorot_base PkgConfig::JANSSON)
target_compile_definitions(bench_sweep PRIVATE AUTOROT_BIN="$<TARGET_FILE:autorot>")
add_dependencies(bench_sweep autorot)
autorot_warnings(bench_sweep)
