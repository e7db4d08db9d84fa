# Render tests: headless through OSMesa (llvmpipe). Golden images in golden/ (see the test's
# header for AUTOROT_REGEN_GOLDEN).
autorot_test(test_render SOURCES test_render.c LIBS autorot_render PkgConfig::CAIRO TIMEOUT 120)
# Third-party leaks (OSMesa's screen, fontconfig's caches) are suppressed for LeakSanitizer.
set_property(TEST test_render APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")

# Both GL paths in one process (OSMesa and an SDL window). Under the dummy video driver it
# skips; with xvfb-run (Debian package xvfb) it runs for real against Xvfb's GLX (llvmpipe).
autorot_test(test_render_sdl SOURCES test_render_sdl.c LIBS autorot_render TIMEOUT 60)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME test_render_sdl_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_render_sdl>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_render_sdl_xvfb PROPERTIES TIMEOUT 60 ENVIRONMENT
    "SDL_VIDEODRIVER=x11;SDL_AUDIODRIVER=dummy;AUTOROT_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUTOROT_BINARY_DIR=${PROJECT_BINARY_DIR};LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()
set_property(TEST test_render_sdl APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")

# render/math3d.h, the scene's linear algebra (header only).
autorot_test(test_math3d SOURCES test_math3d.c LIBS autorot_render)
