# autorot_app_lesson: the syllabus's lessons: their files (lesson_file), names to paths
# (lesson_find, over app/cli's cli_find), a lesson ready to fly
# (lesson_open), the syllabus (lesson_list), the grade and the live callouts (lesson_grade:
# pure, the window's too) and the callouts on the HUD (lesson_callouts: the replay's and the
# window's; render/render.h's types only); a lesson's flight flown headless and graded
# (lesson_fly: `autorot grade`'s and the window's finish, over app/run's pilots).
add_library(autorot_app_lesson STATIC lesson_file.c lesson_find.c lesson_open.c lesson_list.c
  lesson_grade.c lesson_callouts.c lesson_fly.c)
target_include_directories(autorot_app_lesson PUBLIC ${PROJECT_SOURCE_DIR})
# render/render.h's types only, as app/view: no GL, no SDL linked (the cockpit model links it).
target_link_libraries(autorot_app_lesson PUBLIC autorot_app_cli autorot_app_run
  autorot_app_debrief autorot_pilots autorot_files autorot_model PkgConfig::JANSSON)
autorot_warnings(autorot_app_lesson)
