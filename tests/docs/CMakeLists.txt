# The documentation tested like code (test_docs.c): README.md's and docs/*.md's examples run
# through the autorot executable and every reference resolves; the fixture proves the harness
# finds what it should. The examples fly, solve and render (about a minute in release): label
# "heavy", so that the ASan stage leaves them to the release build (their code runs under ASan
# in the other tests).
autorot_test(test_docs SOURCES test_docs.c LIBS PkgConfig::JANSSON m TIMEOUT 900)
add_dependencies(test_docs autorot)
set_property(TEST test_docs APPEND PROPERTY LABELS heavy)
autorot_test_entry(test_docs_fixture test_docs TIMEOUT 60 ARGS --fixture --root
  ${CMAKE_CURRENT_SOURCE_DIR}/fixture README.md docs/other.md)
