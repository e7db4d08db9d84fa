# The cockpit under an X server (Xvfb, Debian package xvfb): the autorot executable's window,
# driven by SDL's virtual joystick and scripted key events. Without xvfb-run at configure time
# the test is not registered (scripts/setup-debian installs it).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_executable(test_fly test_fly.c)
  target_link_libraries(test_fly PRIVATE autorot_testkit autorot_pilots autorot_render
    autorot_audio PkgConfig::JANSSON)
  autorot_warnings(test_fly)
  add_dependencies(test_fly autorot)
  add_test(NAME test_fly
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_fly PROPERTIES TIMEOUT 600 ENVIRONMENT
    "SDL_VIDEODRIVER=x11;SDL_AUDIODRIVER=dummy;AUTOROT_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUTOROT_BINARY_DIR=${PROJECT_BINARY_DIR};AUTOROT_BIN=$<TARGET_FILE:autorot>;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()
