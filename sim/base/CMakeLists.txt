# autorot_base: what every room may use and that is not physics (the monotonic clock, the
# version, a series of samples and its quantiles).
add_library(autorot_base STATIC clock.c version.c series.c)
target_include_directories(autorot_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_base PRIVATE ${MATH_LIB})
# version.c reads the header cmake/version.cmake writes at every build (the commit).
target_include_directories(autorot_base PRIVATE ${AUTOROT_GENERATED_DIR})
add_dependencies(autorot_base autorot_version_header)
autorot_warnings(autorot_base)
