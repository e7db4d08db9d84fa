# autorot_base: what every room may use and that is not physics (the monotonic clock).
add_library(autorot_base STATIC clock.c)
target_include_directories(autorot_base PUBLIC ${PROJECT_SOURCE_DIR})
autorot_warnings(autorot_base)
