#!/bin/sh
# test_package.sh BUILD_DIR: the Debian package, built from this build tree by cpack (as
# scripts/package does from a tree of its own), checked, and then installed on this machine.
#
# What it does to the machine: as root, and only as root, it installs the package with
# `dpkg -i` (autorot in /usr/bin, its data in /usr/share/autorot), runs `autorot sim default`
# from /tmp, and removes it with `dpkg -r`, also when a check fails on the way. CI runs as root
# on a disposable machine, so there it always runs. Not root (a developer's machine), it cannot
# install a package: it says so and exits 77, which ctest reports as skipped, not passed. A
# package autorot that is installed already (one this test did not put there) fails it rather
# than be replaced and removed. A missing tool (dpkg-deb, lintian) fails it too:
# scripts/setup-debian installs them.
set -eu
build=$1
t=$(mktemp -d /tmp/autorot-package-XXXXXX)
installed=0
cleanup() {
    if [ "$installed" = 1 ]; then dpkg -r autorot >/dev/null 2>&1 || true; fi
    rm -rf "$t"
}
trap cleanup EXIT
fail() {
    echo "test_package: FAILED: $*" >&2
    exit 1
}
for tool in cpack dpkg-deb dpkg-shlibdeps lintian; do
    command -v $tool >/dev/null || fail "$tool is missing (scripts/setup-debian installs it)"
done

# The package.
(cd "$build" && cpack -G DEB -B "$t/pkg") >"$t/cpack.log" 2>&1 || fail "cpack: $(tail -20 "$t/cpack.log")"
deb=$(ls "$t"/pkg/autorot_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "cpack made no autorot_*.deb: $(tail -5 "$t/cpack.log")"
dpkg-deb --field "$deb" Depends >"$t/depends"
for lib in libode libjansson libsdl2 libcairo libosmesa libipopt; do
    grep -q "$lib" "$t/depends" || fail "Depends (from dpkg-shlibdeps) has no $lib: $(cat "$t/depends")"
done
dpkg-deb --contents "$deb" >"$t/contents"
for f in ./usr/bin/autorot ./usr/share/autorot/scenarios/default.json \
    ./usr/share/man/man1/autorot.1.gz ./usr/share/applications/autorot.desktop \
    ./usr/share/doc/autorot/copyright ./usr/share/doc/autorot/changelog.gz; do
    grep -q " $f\$" "$t/contents" || fail "the package has no $f"
done
# lintian: no errors (its warnings are explained in docs/install.md).
lintian --fail-on error "$deb" >"$t/lintian.txt" 2>&1 || fail "lintian: $(cat "$t/lintian.txt")"
grep '^E:' "$t/lintian.txt" && fail "lintian errors: $(cat "$t/lintian.txt")"

# Installed on this machine, run, removed.
if [ "$(id -u)" -ne 0 ]; then
    echo "test_package: SKIPPED the dpkg -i / dpkg -r part: not root (the package was built and" \
        "checked: $deb)"
    exit 77
fi
if dpkg-query -W -f='${Status}' autorot 2>/dev/null | grep -q 'install ok installed'; then
    fail "a package autorot is installed already: this test would replace and remove it (dpkg -r autorot first)"
fi
dpkg -i "$deb" >"$t/dpkg.log" 2>&1 || { installed=1; fail "dpkg -i: $(cat "$t/dpkg.log")"; }
installed=1
[ -x /usr/bin/autorot ] || fail "dpkg -i put no /usr/bin/autorot"
mkdir -p "$t/home"
(cd /tmp && HOME="$t/home" XDG_DATA_HOME="$t/home/data" XDG_CACHE_HOME="$t/home/cache" \
    XDG_CONFIG_HOME="$t/home/config" XDG_DATA_DIRS=/usr/share /usr/bin/autorot sim default) \
    >"$t/sim.json" 2>"$t/sim.err" || fail "autorot sim default from /tmp: $(cat "$t/sim.err")"
grep -q '"verdict": "safe"' "$t/sim.json" || fail "autorot sim default: $(cat "$t/sim.json")"
grep -q '"scenario": "/usr/share/autorot/scenarios/default.json"' "$t/sim.json" ||
    fail "the package's autorot did not fly /usr/share/autorot/scenarios/default.json"
dpkg -r autorot >"$t/dpkg.log" 2>&1 || fail "dpkg -r: $(cat "$t/dpkg.log")"
installed=0
[ ! -e /usr/bin/autorot ] || fail "dpkg -r left /usr/bin/autorot"
[ ! -e /usr/share/autorot ] || fail "dpkg -r left /usr/share/autorot"
echo "test_package: $(basename "$deb") built, lintian-clean of errors, installed, run and removed"
