# The flare debrief (app/debrief/flare*.h): the detector and the comparison on synthetic
# histories with known flares (no solve, under a second), and on the model (one optimizer solve
# of the 600 ft hover failure, reused for every flight: the paper's conclusion 2).
autorot_test(test_flare SOURCES test_flare.c LIBS autorot_app_debrief PkgConfig::CAIRO
  TIMEOUT 120)
autorot_test(test_debrief SOURCES test_debrief.c LIBS autorot_app TIMEOUT 300)
# fontconfig's one-off configuration leak, as for tests/plot.
set_property(TEST test_flare APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan-plot.supp:print_suppressions=0")
set_property(TEST test_debrief APPEND PROPERTY ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")

# The lessons' measures and grade (app/debrief/measures.h, app/lesson/lesson_grade.h) on
# synthetic flights with known answers: ramps, a dip, excursions shorter and longer than their
# allowance, a gate, a flare, a touchdown and a hover (no flight, no solve: well under a second).
autorot_test(test_measures SOURCES test_measures.c LIBS autorot_app_lesson)
