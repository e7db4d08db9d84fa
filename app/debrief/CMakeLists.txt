# autorot_app_debrief: the debrief figure (the pilot's time histories against the optimal ones).
add_library(autorot_app_debrief STATIC debrief_figure.c)
target_include_directories(autorot_app_debrief PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_debrief PUBLIC autorot_plot autorot_optimal autorot_world
  autorot_files autorot_model)
autorot_warnings(autorot_app_debrief)
