# check_boundaries.cmake: the rooms' boundaries, checked on every #include of the tree.
#
#   cmake -DSRC=<tree> -P check_boundaries.cmake
#
# The rules (docs/conventions.md, "Rooms and their public headers"):
# 1. A room includes headers only from the rooms below it (DEPS below); app/ may use them all.
# 2. A private header (PRIVATE below) is included only from its own folder, and from tests/
#    (the room's white-box unit tests). Every other header of a room is its public interface.
# 3. Third-party headers only where their room owns them: no SDL, GL, cairo or libpng in sim/,
#    no GL or cairo in input/ and audio/, no SDL or GL in render/plot/, and sqlite3.h in
#    logbook/ alone (nowhere else in the tree, tests and benches included).
# 4. sim/world reads only the file layer's value types (the scenario it flies, the telemetry
#    row it produces, the error record): scenario.h, telemetry.h, file_error.h.
# 5. A public header re-exports nothing private: it includes no private header, not even its
#    own folder's (whoever includes the public one would get the private one too).
# 6. The cockpit model (SDL_FREE below: app/fly's screens, flight and jobs, which a test drives
#    without SDL) includes no SDL header, directly or through any header of ours it includes.
# tests/ and bench/ are outside the rooms (they may include any public header; tests/ also
# private ones). Each violation is printed as FILE:LINE: what; any violation fails the check.
cmake_minimum_required(VERSION 3.16)
if(NOT SRC)
  message(FATAL_ERROR "usage: cmake -DSRC=<tree> -P check_boundaries.cmake")
endif()

set(ROOMS sim/base sim/model sim/files sim/world sim/optimal render/plot render input audio logbook
  app)
set(DEPS_sim/base "")
set(DEPS_sim/model sim/base)
set(DEPS_sim/files sim/base sim/model)
set(DEPS_sim/world sim/base sim/model sim/files)
set(DEPS_sim/optimal sim/base sim/model sim/files sim/world)
set(DEPS_render/plot sim/base sim/model sim/files)
set(DEPS_render sim/base sim/model sim/files render/plot)
set(DEPS_input sim/base sim/model sim/files sim/world sim/optimal)
set(DEPS_audio sim/base sim/model sim/files sim/world)
set(DEPS_logbook sim/base sim/model sim/files)
set(DEPS_app sim/base sim/model sim/files sim/world sim/optimal render/plot render input audio
  logbook)

set(PRIVATE
  sim/files/json_where.h
  sim/optimal/ocp_internal.h sim/optimal/node.h sim/optimal/collocation.h sim/optimal/psd.h
  render/render_internal.h render/scene_geom.h render/mesh.h render/gl_loader.h
  render/backend.h render/math3d.h
  render/plot/figures_internal.h render/plot/plot_internal.h
  input/controls.h
  logbook/logbook_internal.h
  app/fly/fly_calibrate.h app/fly/cockpit_internal.h app/debrief/flare.h
  app/debrief/flare_debrief_internal.h)

# The cockpit model's files (regular expressions on the path).
set(SDL_FREE "^app/fly/(cockpit[a-z_]*|fly|fly_screens|fly_calibrate|logbook)\\.[ch]$")

set(WORLD_FILES_ALLOWED sim/files/scenario.h sim/files/telemetry.h sim/files/file_error.h)

# Third-party include prefixes a room may not use (regular expressions on the <...> name).
set(BANNED_sim "^(SDL|GL/|cairo|png\\.h)")
set(BANNED_input "^(GL/|cairo)")
set(BANNED_audio "^(GL/|cairo)")
set(BANNED_render/plot "^(SDL|GL/)")
set(SQLITE_HEADER "^sqlite3")

# The room of a path (relative to SRC), or "" for tests/, bench/ and the rest.
function(room_of path out)
  set(r "")
  foreach(room ${ROOMS})
    string(LENGTH "${room}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${room}/" AND r STREQUAL "")
      set(r ${room})
    endif()
  endforeach()
  set(${out} "${r}" PARENT_SCOPE)
endfunction()

# In the project's own tree, a private header that no longer exists is a stale rule.
if(EXISTS "${SRC}/CMakeLists.txt")
  foreach(h ${PRIVATE})
    if(NOT EXISTS "${SRC}/${h}")
      message(FATAL_ERROR "check_boundaries.cmake: the private header ${h} does not exist")
    endif()
  endforeach()
endif()

file(GLOB_RECURSE sources RELATIVE "${SRC}" "${SRC}/*.c" "${SRC}/*.h" "${SRC}/*.inc")
set(violations 0)
set(checked 0)
foreach(f ${sources})
  if(f MATCHES "^(build|out|\\.git)" OR f MATCHES "/(build|out)[^/]*/")
    continue()
  endif()
  room_of("${f}" room)
  get_filename_component(dir "${f}" DIRECTORY)
  string(REGEX MATCH "^[a-z]+" top "${f}")
  file(STRINGS "${SRC}/${f}" lines REGEX "^[ \t]*#[ \t]*include")
  if(NOT lines)
    continue()
  endif()
  file(READ "${SRC}/${f}" text)
  set("INC_${f}" "")
  set("SDL_${f}" "")
  list(FIND PRIVATE "${f}" f_private)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]+)[\">]")
      continue()
    endif()
    set(kind "${CMAKE_MATCH_1}")
    set(inc "${CMAKE_MATCH_2}")
    # The line number, for the message: file(STRINGS) keeps none.
    string(FIND "${text}" "${line}" pos)
    string(SUBSTRING "${text}" 0 ${pos} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines lineno)
    math(EXPR lineno "${lineno} + 1")
    math(EXPR checked "${checked} + 1")
    if(kind STREQUAL "<")
      if(inc MATCHES "^SDL")
        set("SDL_${f}" "${lineno}")
      endif()
      set(banned "")
      if(room MATCHES "^sim/")
        set(banned "${BANNED_sim}")
      elseif(DEFINED BANNED_${room})
        set(banned "${BANNED_${room}}")
      endif()
      if(banned AND inc MATCHES "${banned}")
        message("${f}:${lineno}: <${inc}> is not this room's (${room}) to use")
        math(EXPR violations "${violations} + 1")
      elseif(inc MATCHES "${SQLITE_HEADER}" AND NOT room STREQUAL "logbook"
             AND NOT f MATCHES "^tests/boundaries/fixture/")
        message("${f}:${lineno}: <${inc}> belongs to logbook/ alone")
        math(EXPR violations "${violations} + 1")
      endif()
      continue()
    endif()
    if(NOT EXISTS "${SRC}/${inc}")
      continue() # a sibling include ("kernel.inc") or generated; the compiler checks those
    endif()
    list(APPEND "INC_${f}" "${inc}")
    room_of("${inc}" target_room)
    get_filename_component(inc_dir "${inc}" DIRECTORY)
    # Rule 2: private headers.
    list(FIND PRIVATE "${inc}" priv)
    if(priv GREATER -1 AND NOT inc_dir STREQUAL dir AND NOT top STREQUAL "tests")
      message("${f}:${lineno}: \"${inc}\" is private to ${inc_dir}/")
      math(EXPR violations "${violations} + 1")
    endif()
    # Rule 5: a public header re-exports no private one.
    if(priv GREATER -1 AND NOT room STREQUAL "" AND f MATCHES "\\.h$" AND f_private EQUAL -1)
      message("${f}:${lineno}: the public header re-exports the private \"${inc}\"")
      math(EXPR violations "${violations} + 1")
    endif()
    if(room STREQUAL "" OR target_room STREQUAL "" OR target_room STREQUAL room)
      continue()
    endif()
    # Rule 1: only the rooms below.
    list(FIND DEPS_${room} "${target_room}" ok)
    if(ok EQUAL -1)
      message("${f}:${lineno}: ${room} may not include ${target_room} (\"${inc}\")")
      math(EXPR violations "${violations} + 1")
    endif()
    # Rule 4.
    if(room STREQUAL "sim/world" AND target_room STREQUAL "sim/files")
      list(FIND WORLD_FILES_ALLOWED "${inc}" wok)
      if(wok EQUAL -1)
        message("${f}:${lineno}: sim/world reads only the file layer's value types, not \"${inc}\"")
        math(EXPR violations "${violations} + 1")
      endif()
    endif()
  endforeach()
endforeach()

# Rule 6: the cockpit model's files reach no SDL header through any chain of our includes.
foreach(f ${sources})
  if(NOT f MATCHES "${SDL_FREE}" OR NOT DEFINED "INC_${f}")
    continue()
  endif()
  set(seen "${f}")
  set(todo "${f}")
  set(chain_${f} "${f}")
  while(todo)
    list(POP_FRONT todo g)
    if(NOT "${SDL_${g}}" STREQUAL "")
      message("${f}: includes SDL (${chain_${g}}: <SDL...> at line ${SDL_${g}}), but the cockpit model is SDL-free")
      math(EXPR violations "${violations} + 1")
      break()
    endif()
    foreach(h ${INC_${g}})
      list(FIND seen "${h}" k)
      if(k EQUAL -1)
        list(APPEND seen "${h}")
        list(APPEND todo "${h}")
        set(chain_${h} "${chain_${g}} -> ${h}")
      endif()
    endforeach()
  endwhile()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "no includes found under ${SRC}: the check checked nothing")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} boundary violation(s) in ${checked} includes")
endif()
message("boundaries: ${checked} includes, none crosses a room's boundary")
