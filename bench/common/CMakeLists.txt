# bench/common: what the bench programs share (series of samples and their quantiles).
add_library(autorot_bench_common STATIC series.c)
target_include_directories(autorot_bench_common PUBLIC ${PROJECT_SOURCE_DIR})
autorot_warnings(autorot_bench_common)
