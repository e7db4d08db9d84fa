autorot_test(test_world SOURCES test_world.c LIBS autorot_world)
autorot_test(test_session SOURCES test_session.c LIBS autorot_pilots)
autorot_test(test_skids SOURCES test_skids.c LIBS autorot_pilots)
