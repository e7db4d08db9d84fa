# autorot_app_logbook: the logbook's views for `autorot logbook`: the progress figure (cairo,
# render/plot) and the instructor's static HTML report.
add_library(autorot_app_logbook STATIC logbook_figure.c logbook_report.c)
target_include_directories(autorot_app_logbook PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_logbook PUBLIC autorot_logbook autorot_plot autorot_files
  PkgConfig::JANSSON)
autorot_warnings(autorot_app_logbook)
