#!/usr/bin/env bash
# scripts/mesa-prefix.sh DIR [MESA_VERSION]
#
# Puts one Mesa release from the Debian archive this machine already uses into DIR, without
# installing anything system-wide, and writes DIR/env, which makes glassay (and anything else
# started from that shell) use it:
#
#   scripts/mesa-prefix.sh /tmp/mesa-25 25.0.7   # Debian 12's bookworm-backports Mesa
#   . /tmp/mesa-25/env && build/glassay run --backend egl --out report-25
#   GALLIUM_DRIVER=zink build/glassay run --backend egl --out report-zink   # zink on lavapipe
#
# The archive's address is read from this machine's apt sources (the URI that serves its own
# Debian release); every suite of that release is searched for the version asked for. The
# packages are fetched with apt-get download into a private apt state under DIR and unpacked
# with dpkg-deb -x. DIR/env also records GLASSAY_MESA_VERSION, which `scripts/mesa-prefix.sh
# --check DIR` and the suite's own tests use to confirm a run really used this Mesa.
#
# Exit status: 0 done; 2 bad arguments, no usable apt source, or a prefix that lacks a library
# glassay needs (one line on stderr naming it); 3 the archive could not be reached.
set -euo pipefail

# The libraries glassay loads from a prefix, relative to DIR; --check names the first missing.
GLASSAY_PREFIX_LIBS="usr/lib/x86_64-linux-gnu/libOSMesa.so.8
usr/lib/x86_64-linux-gnu/libEGL_mesa.so.0
usr/lib/x86_64-linux-gnu/libgbm.so.1
usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
usr/share/glvnd/egl_vendor.d/50_mesa.json"
# Optional: zink needs a Vulkan loader and lavapipe.
GLASSAY_PREFIX_VULKAN="usr/lib/x86_64-linux-gnu/libvulkan_lvp.so lvp_icd.json"

die() {
    echo "mesa-prefix: $2" >&2
    exit "$1"
}

check_prefix() {
    local dir=$1 f
    [ -f "$dir/env" ] || die 2 "$dir is not a Mesa prefix: $dir/env is missing"
    for f in $GLASSAY_PREFIX_LIBS; do
        [ -e "$dir/$f" ] || die 2 "$dir lacks $f, which glassay needs"
    done
}

# Prints "URI" of the first apt source that serves the machine's own Debian release.
debian_mirror() {
    local codename=$1 f
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
        [ -f "$f" ] || continue
        awk -v c="$codename" '$1 == "deb" { i = 2; if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
            if ($(i + 1) == c) { print $i; exit } }' "$f"
    done
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] || continue
        # deb822 stanzas: URIs and Suites of each paragraph.
        awk -v c="$codename" 'BEGIN { RS = ""; FS = "\n" }
            { uri = ""; ok = 0
              for (i = 1; i <= NF; i++) {
                if ($i ~ /^URIs:/) { split($i, u, /[ \t]+/); uri = u[2] }
                if ($i ~ /^Suites:/) { n = split($i, s, /[ \t]+/); for (j = 2; j <= n; j++) if (s[j] == c) ok = 1 }
              }
              if (ok && uri != "") { print uri; exit } }' "$f"
    done
}

if [ "${1:-}" = "--check" ]; then
    [ $# -eq 2 ] || die 2 "usage: scripts/mesa-prefix.sh --check DIR"
    check_prefix "$2"
    exit 0
fi
[ $# -ge 1 ] && [ $# -le 2 ] || die 2 "usage: scripts/mesa-prefix.sh DIR [MESA_VERSION] (default 25.0.7)"
DIR=$1
VERSION=${2:-25.0.7}
[[ $VERSION =~ ^[0-9]+\.[0-9]+\.[0-9]+$ ]] || die 2 "MESA_VERSION must read like 25.0.7, not '$VERSION'"
command -v apt-get >/dev/null && command -v dpkg-deb >/dev/null ||
    die 2 "apt-get and dpkg-deb are needed (a Debian machine)"
# shellcheck disable=SC1091
CODENAME=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
[ -n "$CODENAME" ] || die 2 "/etc/os-release names no Debian release (VERSION_CODENAME)"
MIRROR=$(debian_mirror "$CODENAME" | head -n1)
[ -n "$MIRROR" ] || die 2 "no apt source in /etc/apt serves Debian $CODENAME"

mkdir -p "$DIR"
DIR=$(cd "$DIR" && pwd)
# A prefix made before for the same release is kept: tests call this on every run.
if [ -f "$DIR/env" ] && grep -qx "export GLASSAY_MESA_VERSION='$VERSION'" "$DIR/env" &&
    (check_prefix "$DIR") 2>/dev/null; then
    echo "mesa-prefix: Mesa $VERSION already in $DIR; use it with: . $DIR/env"
    exit 0
fi
APT_DIR=$DIR/.apt
mkdir -p "$APT_DIR/lists/partial" "$APT_DIR/cache/archives/partial" "$DIR/.debs"
{
    for suite in "$CODENAME" "$CODENAME-updates" "$CODENAME-backports"; do
        echo "deb $MIRROR $suite main"
    done
} >"$APT_DIR/sources.list"
APT=(-o "Dir::Etc::SourceList=$APT_DIR/sources.list" -o "Dir::Etc::SourceParts=/nonexistent"
    -o "Dir::State::Lists=$APT_DIR/lists" -o "Dir::Cache=$APT_DIR/cache"
    -o "Dir::State::Status=/dev/null" -o "APT::Sandbox::User=root")
echo "mesa-prefix: reading $MIRROR ($CODENAME, $CODENAME-updates, $CODENAME-backports)"
# apt-get update exits 0 when a fetch fails unless told otherwise: an unreachable archive must
# read as "could not reach", not as "has no such Mesa".
apt-get "${APT[@]}" --error-on=any update -qq >/dev/null 2>"$APT_DIR/update.log" ||
    die 3 "apt-get update from $MIRROR failed: $(grep -m1 -E '^(E|W):' "$APT_DIR/update.log")"

# The archive's version string of a package for this Mesa release ("" if it has none).
archive_version() {
    apt-cache "${APT[@]}" madison "$1" 2>/dev/null | awk -F'|' -v v="$VERSION" \
        '{ gsub(/ /, "", $2) } index($2, v "-") == 1 { print $2; exit }'
}
MESA_DEB=$(archive_version libgl1-mesa-dri)
[ -n "$MESA_DEB" ] || die 2 "Debian $CODENAME's archive at $MIRROR has no Mesa $VERSION"

# Mesa's packages at that version (which exist depends on the release: 25 split out
# mesa-libgallium, 22 still had libglapi-mesa), then the exact libdrm they were built against.
PACKAGES=()
for p in libosmesa6 libgl1-mesa-dri libegl-mesa0 libgbm1 libglapi-mesa mesa-libgallium \
    mesa-vulkan-drivers; do
    v=$(archive_version "$p")
    if [ -n "$v" ]; then PACKAGES+=("$p=$v"); fi
done
drm=$(apt-cache "${APT[@]}" show "libgl1-mesa-dri=$MESA_DEB" "mesa-libgallium=$MESA_DEB" 2>/dev/null |
    sed -n 's/.*libdrm2 (>= \([^)]*\)).*/\1/p' | sort -V | tail -n1)
# The oldest libdrm of the archive that satisfies that requirement: the one Mesa was built with.
for p in libdrm2 libdrm-amdgpu1 libdrm-intel1 libdrm-nouveau2 libdrm-radeon1; do
    v=""
    for cand in $(apt-cache "${APT[@]}" madison "$p" 2>/dev/null |
        awk -F'|' '{ gsub(/ /, "", $2); print $2 }' | sort -V); do
        if [ -z "$drm" ] || dpkg --compare-versions "$cand" ge "$drm"; then
            v=$cand
            break
        fi
    done
    if [ -n "$v" ]; then PACKAGES+=("$p=$v"); fi
done
# zink's Vulkan loader, from the release itself, in case the machine has none.
v=$(apt-cache "${APT[@]}" madison libvulkan1 2>/dev/null |
    awk -F'|' '{ gsub(/ /, "", $2); print $2; exit }')
if [ -n "$v" ]; then PACKAGES+=("libvulkan1=$v"); fi

echo "mesa-prefix: fetching ${PACKAGES[*]}"
(cd "$DIR/.debs" && rm -f ./*.deb && apt-get "${APT[@]}" download -qq "${PACKAGES[@]}" \
    >/dev/null 2>"$APT_DIR/download.log") ||
    die 3 "apt-get download failed: $(grep -v '^W:' "$APT_DIR/download.log" | tail -n1)"
for deb in "$DIR"/.debs/*.deb; do dpkg-deb -x "$deb" "$DIR"; done

LIB=$DIR/usr/lib/x86_64-linux-gnu
# Vulkan ICD manifests name their library by file name; an absolute path keeps the loader from
# picking the system's lavapipe instead of the prefix's.
if [ -f "$DIR/usr/share/vulkan/icd.d/lvp_icd.json" ]; then
    sed "s|\"library_path\": *\"[^\"]*\"|\"library_path\": \"$LIB/libvulkan_lvp.so\"|" \
        "$DIR/usr/share/vulkan/icd.d/lvp_icd.json" >"$DIR/lvp_icd.json"
fi
cat >"$DIR/env" <<EOF
# Source this file to run on Mesa $VERSION ($MESA_DEB from $MIRROR) unpacked in $DIR.
export GLASSAY_MESA_PREFIX='$DIR'
export GLASSAY_MESA_VERSION='$VERSION'
export LD_LIBRARY_PATH='$LIB'\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}
export LIBGL_DRIVERS_PATH='$LIB/dri'
export GBM_BACKENDS_PATH='$LIB/gbm'
export __EGL_VENDOR_LIBRARY_DIRS='$DIR/usr/share/glvnd/egl_vendor.d'
export VK_ICD_FILENAMES='$DIR/lvp_icd.json'
# zink runs on lavapipe, a CPU Vulkan device, only when software rendering is allowed; it is
# picked per run with GALLIUM_DRIVER=zink.
export LIBGL_ALWAYS_SOFTWARE=1
EOF
check_prefix "$DIR"
echo "mesa-prefix: Mesa $VERSION in $DIR; use it with: . $DIR/env"
