# The cockpit model headless (no display, no SDL linked): every screen driven by commands, and a
# check that the executable needs no SDL library (the model is SDL-free by construction:
# tests/boundaries checks its includes, this its link).
autorot_test(test_cockpit SOURCES test_cockpit.c LIBS autorot_app_cockpit autorot_app_lesson TIMEOUT 300)
set_property(TEST test_cockpit APPEND PROPERTY ENVIRONMENT # fontconfig's caches (cairo's text)
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
add_test(NAME test_cockpit_links_no_sdl
         COMMAND sh -c "readelf -d \"$1\" | grep NEEDED && ! readelf -d \"$1\" | grep -qi sdl"
                 sh $<TARGET_FILE:test_cockpit>)

# The cockpit under an X server (Xvfb, Debian package xvfb): the autorot executable's window,
# driven by SDL's virtual joystick and scripted key events. Without xvfb-run at configure time
# the test is not registered (scripts/setup-debian installs it).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_executable(test_fly test_fly.c)
  target_link_libraries(test_fly PRIVATE autorot_testkit autorot_pilots autorot_input_sdl autorot_render
    autorot_audio PkgConfig::JANSSON)
  autorot_warnings(test_fly)
  add_dependencies(test_fly autorot)
  # Two entries side by side (about 400 s under ASan in one on a quiet 2-core machine): the
  # flights and the input paths; the sound, the clock, calibration, faults and bad input.
  set(fly_env "SDL_VIDEODRIVER=x11;SDL_AUDIODRIVER=dummy;AUTOROT_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUTOROT_BINARY_DIR=${PROJECT_BINARY_DIR};AUTOROT_BIN=$<TARGET_FILE:autorot>;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0;${AUTOROT_TEST_ENV}")
  set(fly_first joystick_flies_the_default_scenario_end_to_end window_screenshot_matches_its_golden
    unknown_until_moved_then_picked_up_and_the_idle_dead_zone inverted_lever
    unplugged_in_flight_and_plugged_back gamepad_through_the_game_controller_api keyboard_fallback)
  # The honest debrief (a held collective's crash against sim), a broken list, a figure that
  # cannot be written, the window answering while the ghost solves; and the dive alone (heavy:
  # its flight in the window with the gauge, the debrief's re-plan of its recording and sim's;
  # the held collective covers the same code).
  set(fly_debrief held_collective_from_600ft_debrief_names_the_loss
    a_broken_scenario_in_the_list_exits_2 a_debrief_figure_that_cannot_be_written_is_said
    the_window_answers_while_the_ghost_solves)
  set(fly_dive dive_debrief_names_the_loss_before_the_impact)
  # A lesson from its briefing to its graded debrief (heavy: 30 s of flight at --clock steps
  # and the disk driver, 40-60 s loaded; test_cockpit flies the same lesson through the same
  # model in a second, and test_lessons_cli its bad input).
  set(fly_lesson a_lesson_from_the_briefing_to_the_graded_debrief)
  set(fly_rest "")
  foreach(t ${fly_first} ${fly_debrief} ${fly_dive} ${fly_lesson})
    list(APPEND fly_rest "-${t}")
  endforeach()
  add_test(NAME test_fly
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly> ${fly_first}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME test_fly_sound_clock
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly> ${fly_rest}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME test_fly_debrief
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly> ${fly_debrief}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME test_fly_dive
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly> ${fly_dive}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME test_fly_lesson
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:test_fly> ${fly_lesson}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The sanitizer build's window computes its H-V diagram with tests/app/fake_hv.sh (the
  # instrumented `autorot hv` child takes 45 s; test_hv_cache runs it under the sanitizers).
  if(AUTOROT_SANITIZE)
    string(APPEND fly_env ";AUTOROT_TEST_FAKE_HV=${PROJECT_SOURCE_DIR}/tests/app/fake_hv.sh")
  endif()
  set_tests_properties(test_fly test_fly_sound_clock test_fly_debrief test_fly_dive
    test_fly_lesson PROPERTIES TIMEOUT 900 ENVIRONMENT "${fly_env}")
  set_property(TEST test_fly_dive test_fly_lesson APPEND PROPERTY LABELS heavy)
endif()
