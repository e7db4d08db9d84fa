# Replay tests: the flight and frames in-process (headless, OSMesa). Golden images and the
# stored ghost in golden/ (see the test's header for AUTOROT_REGEN_GOLDEN).
autorot_test(test_replay SOURCES test_replay.c LIBS autorot_app TIMEOUT 180)
# Third-party leaks (OSMesa's screen, fontconfig's caches) are suppressed for LeakSanitizer.
set_property(TEST test_replay APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")

# The live ghost in-process: the gauge's rules and words, and a late flare flown with the
# deterministic planner until the safe landing is lost (some 80 re-plans: a few seconds).
autorot_test(test_live_ghost SOURCES test_live_ghost.c LIBS autorot_app TIMEOUT 300)
set_property(TEST test_live_ghost APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
