# Tests: one executable per area, registered in ctest. Headless (SDL dummy drivers).
add_library(autorot_testkit INTERFACE)
target_include_directories(autorot_testkit INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# Every test runs with its own XDG directories (empty, in the build tree), so that none reads
# or writes the user's (a scenario in ~/.local/share/autorot, a mapping in ~/.config, the H-V
# cache in ~/.cache) or an installed autorot's /usr/share/autorot; and with
# AUTOROT_HV_COMPUTE=0, so that no replay or debrief spends 10-30 s on an H-V diagram it was
# not written to test (tests/app/test_hv_cache and tests/install set their own).
set(AUTOROT_TEST_XDG ${PROJECT_BINARY_DIR}/tests/xdg)
file(MAKE_DIRECTORY ${AUTOROT_TEST_XDG}/data ${AUTOROT_TEST_XDG}/dirs ${AUTOROT_TEST_XDG}/config
     ${AUTOROT_TEST_XDG}/cache)
set(AUTOROT_TEST_ENV "XDG_DATA_HOME=${AUTOROT_TEST_XDG}/data;XDG_DATA_DIRS=${AUTOROT_TEST_XDG}/dirs;XDG_CONFIG_HOME=${AUTOROT_TEST_XDG}/config;XDG_CACHE_HOME=${AUTOROT_TEST_XDG}/cache;AUTOROT_HV_COMPUTE=0")

function(autorot_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE autorot_testkit ${T_LIBS})
  autorot_warnings(${name})
  autorot_test_entry(${name} ${name} TIMEOUT "${T_TIMEOUT}" ARGS ${T_ARGS})
endfunction()

# One more ctest entry of a test executable, with its cases chosen by ARGS (testkit.h's
# TESTKIT_ONLY: names to run, or -names to skip), so that a heavy file's cases run in parallel.
function(autorot_test_entry name exe)
  cmake_parse_arguments(T "" "TIMEOUT" "ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${exe} ${T_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "SDL_VIDEODRIVER=dummy;SDL_AUDIODRIVER=dummy;AUTOROT_SOURCE_DIR=${PROJECT_SOURCE_DIR};AUTOROT_BINARY_DIR=${PROJECT_BINARY_DIR};${AUTOROT_TEST_ENV}")
endfunction()

foreach(area boundaries model files world optimal threads input render plot audio logbook app replay
  debrief fly docs install sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
