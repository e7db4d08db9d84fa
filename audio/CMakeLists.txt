# audio/: the sound. autorot_audio is the synthesis, the flight's parameter blocks, the
# replay's soundtrack and the WAV writer: pure C on sim/ (no SDL; sim/world's touchdown.h for
# its type only, no ODE). autorot_audio_sdl is the SDL2 shell for the window, the only SDL code
# here. Dependencies point inward: audio -> sim; sim never uses audio.
add_library(autorot_audio STATIC
  synth.c
  flight.c
  track.c
  wav.c
)
target_include_directories(autorot_audio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_audio PUBLIC autorot_files autorot_model ${MATH_LIB})
autorot_warnings(autorot_audio)

add_library(autorot_audio_sdl STATIC device.c)
target_link_libraries(autorot_audio_sdl PUBLIC autorot_audio PkgConfig::SDL2)
autorot_warnings(autorot_audio_sdl)
