# autorot_pilots: the pilots (hold, schedule, flight-test, optimal, recorded, the power recovery
# around any of them, and the human at the window's controls), the recording file, and the input
# mapping's defaults, curves and text. No SDL (the cockpit model links it without SDL).
add_library(autorot_pilots STATIC
  pilot_hold.c
  pilot_schedule.c
  pilot_flight_test.c
  pilot_optimal.c
  pilot_recorded.c
  pilot_recovery.c
  recording.c
  pilot_human.c
  controls.c
  mapping.c
)
target_include_directories(autorot_pilots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_pilots PUBLIC autorot_optimal autorot_world autorot_files autorot_model)
autorot_warnings(autorot_pilots)

# autorot_input_sdl: the window's devices through SDL2 (joysticks, game controllers, keys), the
# input script played through a virtual SDL device, and the mapping file read (SDL's key names:
# SDL_GetKeyFromName needs no SDL_Init).
add_library(autorot_input_sdl STATIC devices.c script.c mapping_file.c)
target_include_directories(autorot_input_sdl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_input_sdl PUBLIC autorot_pilots autorot_files PkgConfig::SDL2)
autorot_warnings(autorot_input_sdl)
