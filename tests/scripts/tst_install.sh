#!/bin/bash
# Installed like a desktop program: cmake --install into a temporary prefix puts the program,
# its resources, a desktop entry and an icon there, and the installed program, with the source
# tree out of reach, walks (finding its robot under the prefix) and opens the workbench.
#   tst_install.sh BUILD_DIR SOURCE_DIR [python|no-python]
set -euo pipefail
build=$1
src=$(cd "$2" && pwd -P)
python=${3:-no-python}  # python: the build made the Python module, so the install must hold it
tmp=$(mktemp -d /tmp/hexafly-install-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
p=$tmp/prefix
for f in bin/hexafly share/hexafly/resources/robots/drosophila.urdf share/hexafly/resources/scenarios/learn_057.json \
         share/hexafly/resources/hexafly.svg share/applications/hexafly.desktop \
         share/icons/hicolor/scalable/apps/hexafly.svg; do
    [ -e "$p/$f" ] || fail "the install lacks $f"
done
if command -v desktop-file-validate > /dev/null; then
    desktop-file-validate "$p/share/applications/hexafly.desktop" || fail "desktop entry"
fi
# No resource path of the source tree compiled in (debug information may name source files).
if grep -q -a "$src/resources" "$p/bin/hexafly"; then fail "the program holds the path $src/resources"; fi

# The source tree out of reach: a private mount namespace with an empty folder over it, where
# this user may make one (root, or unprivileged user namespaces); otherwise the checks below
# still show the program reads its resources from the prefix.
hide=()
# A sanitizer's suppressions file named under the source tree is copied out of it first.
for v in ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS TSAN_OPTIONS; do
    val=${!v:-}
    if [[ $val == *"suppressions=$src/"* ]]; then
        f=$(sed -E "s|.*suppressions=($src/[^:]*).*|\1|" <<< "$val")
        cp "$f" "$tmp/$v.supp"
        export "$v=${val//$f/$tmp/$v.supp}"
    fi
done
if unshare -m --propagation private true 2> /dev/null; then
    hide=(unshare -m --propagation private sh -c 'mount -t tmpfs none "$0" && exec "$@"' "$src")
elif unshare -rm true 2> /dev/null; then
    hide=(unshare -rm sh -c 'mount -t tmpfs none "$0" && exec "$@"' "$src")
else
    echo "note: cannot hide $src here (no mount namespace); checking the resource paths only"
fi
cd "$tmp"
env -u HEXAFLY_RESOURCES "${hide[@]}" "$p/bin/hexafly" --headless walk --duration 2 --out "$tmp/walk" --quiet \
    > "$tmp/walk.log" 2>&1 || { cat "$tmp/walk.log"; fail "the installed walk"; }
robot=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["settings"]["robot"])' "$tmp/walk/summary.json")
[ "$robot" = "$(cd "$p" && pwd -P)/share/hexafly/resources/robots/drosophila.urdf" ] ||
    fail "the walk read its robot from $robot, not the prefix"

# The Python package, where the build made it: imported from the prefix alone, it finds its
# robot there too.
if [[ $python == python ]]; then
    so=$(find "$p" -name '_hexafly*.so' | head -1)
    [[ -n $so ]] || fail "the build made the Python module, the install lacks it"
    pkg=$(dirname "$so")
    env -u HEXAFLY_RESOURCES PYTHONPATH="$(dirname "$pkg")" "${hide[@]}" /usr/bin/python3 -c '
import hexafly, sys
s = hexafly.settings("walk")
assert s["robot"].startswith(sys.argv[1]), s["robot"]
sim = hexafly.Simulation("walk", seed=1)
sim.step(10)
' "$(cd "$pkg" && pwd -P)/resources" > "$tmp/py.log" 2>&1 || { cat "$tmp/py.log"; fail "the installed Python package"; }
fi

# The workbench starts (offscreen, no 3D view without OpenGL) and keeps running until stopped.
set +e
env -u HEXAFLY_RESOURCES DISPLAY=:hexafly-none QT_QPA_PLATFORM=offscreen \
    timeout 8 "${hide[@]}" "$p/bin/hexafly" > "$tmp/gui.log" 2>&1
rc=$?
set -e
[ $rc -eq 124 ] || { cat "$tmp/gui.log"; fail "the installed workbench ended with status $rc before it was stopped"; }
if grep -i -q "cannot\|error\|failed" "$tmp/gui.log"; then cat "$tmp/gui.log"; fail "the workbench complained"; fi
echo "install: ok ($(du -sh "$p" | cut -f1) under the prefix)"
