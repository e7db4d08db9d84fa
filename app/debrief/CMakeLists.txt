# autorot_app_debrief: the debrief: the pilot's time histories against the optimal ones
# (debrief_figure), and the flare measured and compared, in JSON, words and a figure against
# height (flare, flare_debrief, flare_figure); the lessons' measures on the same history (measures).
add_library(autorot_app_debrief STATIC debrief_figure.c flare.c flare_debrief.c flare_figure.c
  measure_info.c measures.c)
target_include_directories(autorot_app_debrief PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_debrief PUBLIC autorot_app_cli autorot_plot autorot_optimal
  autorot_world autorot_files autorot_model PkgConfig::JANSSON)
autorot_warnings(autorot_app_debrief)
