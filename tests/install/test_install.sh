#!/bin/sh
# test_install.sh BUILD_DIR SOURCE_DIR HV_CACHE_SEED: autorot installed with `cmake --install`
# into a temporary prefix and used as a user would, from another directory, with XDG
# directories of its own (nothing of the build or source tree on its way: the executable must
# find its files beside itself). Any failure says what and exits 1; a tool it needs that is
# missing fails it too (scripts/setup-debian installs them all).
set -eu
build=$1
src=$2
seed=$3
t=$(mktemp -d /tmp/autorot-install-XXXXXX)
trap 'rm -rf "$t"' EXIT
fail() {
    echo "test_install: FAILED: $*" >&2
    exit 1
}
for tool in man groff desktop-file-validate xvfb-run bash; do
    command -v $tool >/dev/null || fail "$tool is missing (scripts/setup-debian installs it)"
done

p=$t/prefix
cmake --install "$build" --prefix "$p" >"$t/install.log" || fail "cmake --install: $(cat "$t/install.log")"
touch "$t/stamp"
A=$p/bin/autorot
for f in bin/autorot share/autorot/scenarios/default.json share/autorot/scenarios/helicopters/s58.json \
    share/autorot/assets/input/default.json share/man/man1/autorot.1.gz \
    share/bash-completion/completions/autorot share/applications/autorot.desktop \
    share/icons/hicolor/scalable/apps/autorot.svg share/doc/autorot/README.md \
    share/doc/autorot/formats.md share/doc/autorot/copyright; do
    [ -e "$p/$f" ] || fail "the install has no $f"
done
[ -d "$p/share/autorot/scenarios/lessons" ] || fail "the install has no scenarios/lessons/"

# A user's machine: another directory, its own XDG directories, no system data directory.
mkdir -p "$t/home" "$t/elsewhere" "$t/none"
export HOME="$t/home" XDG_DATA_HOME="$t/home/data" XDG_CONFIG_HOME="$t/home/config"
export XDG_CACHE_HOME="$t/home/cache" XDG_DATA_DIRS="$t/none" SDL_AUDIODRIVER=dummy
export PATH="$p/bin:$PATH"
unset AUTOROT_HV_COMPUTE
cd "$t/elsewhere"

"$A" --version | grep -q '^autorot [0-9]' || fail "autorot --version: $("$A" --version)"
"$A" sim default >"$t/sim.json" 2>"$t/sim.err" || fail "autorot sim default: $(cat "$t/sim.err")"
grep -q '"verdict": "safe"' "$t/sim.json" || fail "autorot sim default did not land safe: $(cat "$t/sim.json")"
grep -q "\"scenario\": \"$p/share/autorot/scenarios/default.json\"" "$t/sim.json" ||
    fail "autorot sim default did not fly the install's scenario: $(grep scenario "$t/sim.json")"
grep -q '"autorot_version": "' "$t/sim.json" || fail "the summary has no autorot_version"
"$A" scenarios --json >"$t/list.json" || fail "autorot scenarios --json"
grep -q '"origin": "install"' "$t/list.json" || fail "autorot scenarios: nothing from the install"
grep -q '"origin": "source"' "$t/list.json" && fail "an installed autorot looked in the source tree"
"$A" trim s58 --speed-kt 60 --json >/dev/null || fail "autorot trim s58 (a helicopter by name)"
if "$A" sim no-such-scenario 2>"$t/bad.err"; then fail "a name that matches nothing ran"; fi
grep -q "hover-600ft" "$t/bad.err" || fail "a name that matches nothing does not list the names: $(cat "$t/bad.err")"
# The lessons, once `autorot lessons` exists (its own branch adds it).
if "$A" --help | grep -q '^  lessons '; then
    "$A" lessons >/dev/null || fail "autorot lessons"
fi

# The H-V cache, seeded as the cache computes (a stand-in child with the S-58's diagram): the
# installed replay and fly read it, for the install's own scenario and helicopter files.
"$seed" "$p/share/autorot/scenarios/default.json" "$XDG_CACHE_HOME/autorot" \
    "$src/tests/app/fake_hv.sh" "$src/tests/app/data/hv-s58.json" >/dev/null ||
    fail "hv_cache_seed could not seed the cache"
AUTOROT_HV_COMPUTE=0 "$A" replay default --no-ghost --frames "$t/frames" --size 160x90 \
    --from 0 --to 0.2 2>"$t/replay.err" >/dev/null || fail "autorot replay: $(cat "$t/replay.err")"
grep -q '"hv_source": "cache"' "$t/frames/summary.json" || fail "replay did not read the H-V cache"

# The window: `autorot fly` with no scenario, from here, under Xvfb; the inset from the cache.
xvfb-run -a -s "-screen 0 1280x720x24" "$A" fly --no-briefing --max-frames 30 >"$t/fly.json" \
    2>"$t/fly.err" ||
    fail "autorot fly --max-frames 30: $(cat "$t/fly.err")"
grep -q '"frames": 30' "$t/fly.json" || fail "autorot fly did not draw 30 frames: $(cat "$t/fly.json")"
grep -q '"hv_source": "cache"' "$t/fly.json" || fail "autorot fly did not show the cached H-V diagram"
grep -q "\"scenario\": \"$p/share/autorot/scenarios/default.json\"" "$t/fly.json" ||
    fail "autorot fly did not fly the install's default scenario"
[ -f "$XDG_DATA_HOME/autorot/logbook.sqlite" ] || fail "the flight's logbook is not \$XDG_DATA_HOME/autorot/logbook.sqlite"

# The manual page renders, without groff's warnings; it covers every command.
man -l "$p/share/man/man1/autorot.1.gz" >"$t/man.txt" 2>"$t/man.err" || fail "man -l: $(cat "$t/man.err")"
[ -s "$t/man.err" ] && fail "man -l warned: $(cat "$t/man.err")"
gzip -dc "$p/share/man/man1/autorot.1.gz" | groff -man -ww -z 2>"$t/groff.err"
[ -s "$t/groff.err" ] && fail "groff warned: $(cat "$t/groff.err")"
for c in $("$A" --help | sed -n 's/^  \([a-z]*\)  .*/\1/p'); do
    grep -q "autorot $c" "$t/man.txt" || fail "the manual page has no autorot $c"
done

# The bash completion: commands, options, and the scenarios' names from the install.
comp() {
    bash -c '. "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _autorot; echo "${COMPREPLY[*]}"' \
        comp "$p/share/bash-completion/completions/autorot" "$@"
}
comp autorot si | grep -qw sim || fail "completion: 'autorot si' gives $(comp autorot si)"
comp autorot sim def | grep -qw default || fail "completion: 'autorot sim def' gives $(comp autorot sim def)"
comp autorot sim --ae | grep -qw -- --aero || fail "completion: 'autorot sim --ae'"
comp autorot sim --aero s | grep -qw simple || fail "completion: 'autorot sim --aero s'"
comp autorot hv s | grep -qw s58 || fail "completion: 'autorot hv s' gives $(comp autorot hv s)"
comp autorot sweep quick.json --executor s | grep -qw slurm || fail "completion: 'autorot sweep ... --executor s' gives $(comp autorot sweep quick.json --executor s)"

# The desktop entry: valid (a hint about two main categories, Game and Education, is only a
# hint: the issue asks for both).
desktop-file-validate "$p/share/applications/autorot.desktop" >"$t/desktop.txt" 2>&1 ||
    fail "desktop-file-validate: $(cat "$t/desktop.txt")"
grep -qiE 'error|warning' "$t/desktop.txt" && fail "desktop-file-validate: $(cat "$t/desktop.txt")"
grep -q '^Exec=autorot fly$' "$p/share/applications/autorot.desktop" || fail "the desktop entry does not run autorot fly"

# Nothing written into the install tree by any of it.
new=$(find "$p" -newer "$t/stamp" ! -type d)
[ -z "$new" ] || fail "written into the install tree: $new"
echo "test_install: the installed autorot works from $t/elsewhere"
