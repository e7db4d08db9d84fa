# autorot_app_cockpit: the cockpit model, no SDL (app/fly/cockpit.h): the flight, its screens
# (cairo pictures) and calibration, its background jobs, the window's logbook (the logbook
# room's SQLite behind it), a lesson's briefing, callouts and grade (app/lesson). tests/fly drives it headless (test_cockpit links no SDL: a test
# checks the executable's libraries).
add_library(autorot_app_cockpit STATIC cockpit.c cockpit_screens.c cockpit_jobs.c fly_screens.c
  fly_calibrate.c logbook.c)
target_include_directories(autorot_app_cockpit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_cockpit PUBLIC autorot_app_job autorot_app_run autorot_app_view
  autorot_app_debrief autorot_app_lesson autorot_pilots autorot_logbook PkgConfig::CAIRO)
target_compile_definitions(autorot_app_cockpit PRIVATE AUTOROT_VERSION="${PROJECT_VERSION}")
autorot_warnings(autorot_app_cockpit)

# autorot_app_fly: the window's SDL shell (fly_shell.c: fly_run) around the model: events to
# commands, the devices, the input script, the frames presented and paced, the sound
# (audio/'s SDL device).
add_library(autorot_app_fly STATIC fly_shell.c fly_audio.c)
target_include_directories(autorot_app_fly PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_app_fly PUBLIC autorot_app_cockpit autorot_audio_sdl
  autorot_input_sdl autorot_render PkgConfig::SDL2)
autorot_warnings(autorot_app_fly)
