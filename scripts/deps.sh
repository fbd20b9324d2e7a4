# Sourced by the other scripts: the Debian 12 packages glassay builds, runs and tests with, and
# a function that installs the missing ones (through apt-get when root, else it prints the line).
GLASSAY_BUILD_PACKAGES="g++ cmake make pkg-config libosmesa6-dev libegl-dev libegl-mesa0
  libgl1-mesa-dri libgl-dev libglm-dev libopenimageio-dev libopenexr-dev nlohmann-json3-dev
  libcli11-dev libfmt-dev"
GLASSAY_TEST_PACKAGES="libgtest-dev chromium"

glassay_install_missing() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
            missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -eq 0 ]; then
        echo "glassay: installing ${missing[*]}"
        apt-get update -qq &&
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
                "${missing[@]}" >/dev/null
    else
        echo "glassay: missing packages; run:" >&2
        echo "  sudo apt-get install -y ${missing[*]}" >&2
        return 1
    fi
}

glassay_build() {
    local build_dir=$1
    shift
    cmake -S "$GLASSAY_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null &&
        cmake --build "$build_dir" -j "$(nproc)"
}
