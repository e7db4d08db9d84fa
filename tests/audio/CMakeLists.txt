# Audio tests: the synthesis offline (spectrum, clicks, block sizes), the WAV writer, the
# replay soundtrack from telemetry rows, and the SDL shell under SDL's disk driver (no sound
# card). Each test says what it asserts and why its tolerance is what it is.
autorot_test(test_synth SOURCES test_synth.c LIBS autorot_audio TIMEOUT 120)
autorot_test(test_synth_r22 SOURCES test_synth_r22.c LIBS autorot_audio TIMEOUT 60)
autorot_test(test_wav SOURCES test_wav.c LIBS autorot_audio TIMEOUT 60)
target_compile_definitions(test_wav PRIVATE _POSIX_C_SOURCE=200809L)
autorot_test(test_track SOURCES test_track.c LIBS autorot_audio TIMEOUT 60)
autorot_test(test_audio_device SOURCES test_audio_device.c LIBS autorot_audio_sdl TIMEOUT 120)
target_compile_definitions(test_audio_device PRIVATE _POSIX_C_SOURCE=200809L)
# The callback runs on SDL's audio thread against the triple buffer: the TSan build runs it too.
set_property(TEST test_audio_device APPEND PROPERTY LABELS threads)
add_dependencies(autorot_threaded_tests test_audio_device)
