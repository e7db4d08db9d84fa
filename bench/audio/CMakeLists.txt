# bench/audio: the synthesis's cost per second of 48 kHz audio against a bare sine floor.
add_executable(bench_audio audio.c)
target_link_libraries(bench_audio PRIVATE autorot_audio)
target_compile_definitions(bench_audio PRIVATE _POSIX_C_SOURCE=200809L)
autorot_warnings(bench_audio)
