# autorot_logbook: the logbook (SQLite, Debian's libsqlite3): trainees, flights, grades, the
# recordings beside it, the window's writer thread and the import of directory logbooks. The
# only room that includes sqlite3.h (tests/boundaries checks it).
find_package(Threads REQUIRED)
add_library(autorot_logbook STATIC logbook.c logbook_schema.c logbook_recover.c
  logbook_writer.c logbook_import.c)
target_include_directories(autorot_logbook PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autorot_logbook PUBLIC autorot_files PkgConfig::SQLITE3 PkgConfig::JANSSON
  Threads::Threads ${MATH_LIB})
autorot_warnings(autorot_logbook)
