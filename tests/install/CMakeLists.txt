# The installed autorot, as a user meets it (tests/install/test_install.sh): `cmake --install`
# into a temporary prefix, then from another directory, with XDG directories of its own: the
# version, `autorot sim default`, names found in the install's share directory, the H-V cache
# read by the installed replay and fly (seeded by hv_cache_seed), `autorot fly --max-frames 30`
# under Xvfb, the manual page rendered by man, the bash completion, the desktop entry checked by
# desktop-file-validate, and nothing written into the install tree. About 15 s in release.
add_executable(hv_cache_seed hv_cache_seed.c)
target_link_libraries(hv_cache_seed PRIVATE autorot_app_view)
autorot_warnings(hv_cache_seed)
add_test(NAME test_install
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} $<TARGET_FILE:hv_cache_seed>
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(test_install PROPERTIES TIMEOUT 300 ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
add_dependencies(hv_cache_seed autorot autorot_docs)

# The Debian package (tests/install/test_package.sh): built from this tree by cpack, inspected
# (dpkg-deb, lintian: no errors), and, as root (CI is root on a disposable machine), installed
# with dpkg -i, run from /tmp (`autorot sim default`) and removed with dpkg -r. Not root: the
# test says why and is reported skipped (exit 77), not passed; a missing tool fails it. Not
# in a sanitizer build (a package of an instrumented executable means nothing). About 40 s.
if(NOT AUTOROT_SANITIZE)
  add_test(NAME test_package
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(test_package PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
    RESOURCE_LOCK dpkg)
endif()
