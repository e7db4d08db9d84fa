# The logbook room on real SQLite files, checked from outside with the sqlite3 tool (Debian's
# sqlite3 package): schema and migration, refusals, concurrent writers, killed flights, a
# read-only folder, a full disk, import (about 2 s).
autorot_test(test_logbook SOURCES test_logbook.c LIBS autorot_logbook TIMEOUT 120)
