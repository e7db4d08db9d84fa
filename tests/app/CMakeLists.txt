autorot_test(test_cli SOURCES test_cli.c LIBS PkgConfig::JANSSON)
set_property(TEST test_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_cli autorot)

# Recordings and autorot replay through the executable (two optimizer solves: about 5 s).
autorot_test(test_replay_cli SOURCES test_replay_cli.c LIBS autorot_render PkgConfig::JANSSON
  TIMEOUT 300)
set_property(TEST test_replay_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_replay_cli autorot)

# autorot debrief through the executable: a recording and two pilots against one optimal
# landing (one solve, about 0.5 s), and bad input exiting 2 before any solve.
autorot_test(test_debrief_cli SOURCES test_debrief_cli.c LIBS PkgConfig::JANSSON
  PkgConfig::CAIRO TIMEOUT 300)
set_property(TEST test_debrief_cli APPEND PROPERTY ENVIRONMENT "AUTOROT_BIN=$<TARGET_FILE:autorot>")
add_dependencies(test_debrief_cli autorot)
