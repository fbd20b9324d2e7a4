#!/usr/bin/env bash
# glassay beside piglit on the same machine and driver: the wall time of glassay's suite (whole
# and per family) beside piglit's tests nearest to the four effects, and how many of the fault
# injector's driver bugs each one catches. Writes the tables into docs/benchmark.md.
#
#   bench/piglit-compare.sh [--build DIR] [--out DIR] [--jobs N] [--no-faults] [--faults a,b]
#                           [--doc FILE] [--tables-only]
#
# --build   a build with tests (glassay, libglassay_fault_injector.so, glassay-faults); default
#           build-tests/, configured and built here when it lacks them
# --out     work directory (reports, piglit logs); default build-tests/piglit-compare
# --jobs    glassay --jobs and piglit's tests in parallel (default: nproc)
# --no-faults  times only; --faults  only these faults (default: every one glassay-faults lists
#           except the harmless ones, which imitate no bug)
# --doc     the markdown file whose piglit sections are replaced (default docs/benchmark.md)
# --tables-only  rewrite the tables from an earlier run's --out without running anything
#
# piglit is optional for glassay: only this script needs it (Debian: apt-get install piglit).
# Its tests run with PIGLIT_PLATFORM=surfaceless_egl, each with -auto -fbo, and glassay with
# --backend osmesa; both on Mesa's llvmpipe unless GALLIUM_DRIVER says otherwise.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$ROOT/build-tests
OUT=
JOBS=$(nproc)
DO_FAULTS=1
ONLY_FAULTS=
DOC=$ROOT/docs/benchmark.md
TABLES_ONLY=0
while [ $# -gt 0 ]; do
    case $1 in
    --build) BUILD=$(realpath "$2"); shift 2 ;;
    --out) OUT=$(realpath -m "$2"); shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --no-faults) DO_FAULTS=0; shift ;;
    --faults) ONLY_FAULTS=$2; shift 2 ;;
    --doc) DOC=$(realpath -m "$2"); shift 2 ;;
    --tables-only) TABLES_ONLY=1; shift ;;
    *) echo "piglit-compare: unknown argument $1" >&2; exit 2 ;;
    esac
done
OUT=${OUT:-$BUILD/piglit-compare}
[ "$TABLES_ONLY" -eq 0 ] || [ -f "$OUT/meta.sh" ] ||
    { echo "piglit-compare: --tables-only: no earlier run in $OUT" >&2; exit 2; }
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
export PIGLIT_PLATFORM=surfaceless_egl

# piglit's tests nearest to the four effects (issue 8), as piglit's own test lists name them:
# family, then the command line (binary and arguments). piglit has none listed for aniso.
PIGLIT_TESTS="cubemap|cubemap
cubemap|cubemap npot
cubemap|cubemap-shader
cubemap|fbo-cubemap
cubemap|arb_seamless_cubemap-three-faces-average
cubemap|gl-1.0-texgen
cubemap|texgen
dot3|ext_texture_env_combine-combine --quick
dot3|gl-1.3-texture-env
stencil|stencil-wrap
stencil|stencil-twoside
stencil|gl-2.0-two-sided-stencil
stencil|fbo-stencil drawpixels GL_STENCIL_INDEX8
stencil|fbo-depthstencil clear default_fb"
PIGLIT_TIMEOUT=300  # seconds per piglit test; a hang counts as caught

if [ "$TABLES_ONLY" -eq 0 ]; then
# --- prerequisites ------------------------------------------------------------------------
. "$ROOT/scripts/deps.sh"
glassay_install_missing piglit
PIGLIT_BIN=${PIGLIT_BIN:-$(dirname "$(dpkg -L piglit | grep -m1 '/piglit/bin/cubemap$')")}
[ -x "$PIGLIT_BIN/cubemap" ] || { echo "piglit-compare: no piglit binaries found" >&2; exit 2; }
GLASSAY=$BUILD/glassay
INJECTOR=$BUILD/tests/fault_injector/libglassay_fault_injector.so
FAULTS_TOOL=$BUILD/tests/fault_injector/glassay-faults
if [ ! -x "$GLASSAY" ] || [ ! -f "$INJECTOR" ] || [ ! -x "$FAULTS_TOOL" ]; then
    # shellcheck disable=SC2086  # a list of package names
    glassay_install_missing $GLASSAY_BUILD_PACKAGES libgtest-dev
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLASSAY_BUILD_TESTS=ON \
        >/dev/null
    cmake --build "$BUILD" -j "$(nproc)" --target glassay glassay_fault_injector glassay-faults
fi
rm -rf "$OUT"
mkdir -p "$OUT/piglit" "$OUT/glassay"

# Microseconds, and seconds between two of them: no helper process, whose start-up under load
# would be charged to the test.
now() {
    local t=$EPOCHREALTIME
    echo "${t/[.,]/}"
}
elapsed() {
    local d=$(($2 - $1))
    printf '%d.%02d\n' $((d / 1000000)) $((d % 1000000 / 10000))
}

# One piglit test: DIR INDEX [fault]; writes DIR/INDEX.result ("pass", "fail", "skip", "crash",
# "timeout") and DIR/INDEX.time. Each test runs in its own directory: some write files.
piglit_one() {
    local dir=$1 index=$2 fault=${3:-}
    local line cmd rc start end result
    line=$(printf '%s\n' "$PIGLIT_TESTS" | sed -n "${index}p")
    cmd=${line#*|}
    mkdir -p "$dir/$index.cwd"
    start=$(now)
    set +e
    (
        cd "$dir/$index.cwd"
        if [ -n "$fault" ]; then export LD_PRELOAD=$INJECTOR GLASSAY_FAULT=$fault; fi
        # shellcheck disable=SC2086  # the command line splits into binary and arguments
        exec timeout -k 5 "$PIGLIT_TIMEOUT" "$PIGLIT_BIN"/$cmd -auto -fbo
    ) >"$dir/$index.log" 2>&1
    rc=$?
    set -e
    end=$(now)
    result=$(grep -o '"result": *"[a-z]*"' "$dir/$index.log" | tail -1 | sed 's/.*"\([a-z]*\)"$/\1/')
    if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then result=timeout
    elif [ "$rc" -gt 128 ]; then result=crash
    elif [ -z "$result" ]; then result=crash
    fi
    echo "$result" >"$dir/$index.result"
    elapsed "$start" "$end" >"$dir/$index.time"
}
export -f piglit_one now elapsed
export PIGLIT_TESTS PIGLIT_BIN PIGLIT_TIMEOUT INJECTOR
PIGLIT_COUNT=$(printf '%s\n' "$PIGLIT_TESTS" | wc -l)

# Every listed piglit test, JOBS at a time, into DIR; prints the wall time.
piglit_all() {
    local dir=$1 fault=${2:-} start end
    mkdir -p "$dir"
    start=$(now)
    # The shell's "Segmentation fault" notices for crashing tests go to a log, not the terminal.
    seq 1 "$PIGLIT_COUNT" |
        xargs -P "$JOBS" -I{} bash -c 'piglit_one "$@"' _ "$dir" {} "$fault" 2>>"$dir/shell.log"
    end=$(now)
    elapsed "$start" "$end"
}

# glassay run into DIR, under FAULT when not empty, with extra arguments; prints the wall time.
# Exit status 1 (a case failed) is a result, not an error; 3 (no context under a fault) is
# noted in DIR.exit.
glassay_run() {
    local dir=$1 fault=$2 start end rc
    shift 2
    local preload=()
    [ -z "$fault" ] || preload=(env "LD_PRELOAD=$INJECTOR" "GLASSAY_FAULT=$fault")
    start=$(now)
    set +e
    "${preload[@]}" "$GLASSAY" run --backend osmesa --jobs "$JOBS" --retries 0 --out "$dir" "$@" \
        >"$dir.log" 2>&1
    rc=$?
    set -e
    end=$(now)
    echo "$rc" >"$dir.exit"
    [ "$rc" -le 1 ] || [ "$rc" -eq 3 ] || [ "$rc" -eq 124 ] ||
        { echo "piglit-compare: glassay exited $rc; see $dir.log" >&2; exit 1; }
    elapsed "$start" "$end"
}

# --- the machine ----------------------------------------------------------------------------
DATE=$(date -u +%Y-%m-%dT%H:%MZ)
CPU=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
"$GLASSAY" info --backend osmesa --json >"$OUT/info.json"
RENDERER=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['gl_renderer'])" "$OUT/info.json")
GLVERSION=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['gl_version'])" "$OUT/info.json")
LOAD_BEFORE=$(cut -d' ' -f1 /proc/loadavg)

# --- times ------------------------------------------------------------------------------------
# Mesa's shader cache (~/.cache/mesa_shader_cache) is warm for both: one untimed run of each
# comes first. MESA_SHADER_CACHE_DISABLE=true in the environment times them cold instead.
echo "piglit-compare: warming up (one untimed run of each)"
piglit_all "$OUT/piglit/warm-up" >/dev/null
glassay_run "$OUT/glassay/warm-up" "" >/dev/null
echo "piglit-compare: timing piglit (one test at a time, then $JOBS at a time)"
start=$(now)
for i in $(seq 1 "$PIGLIT_COUNT"); do piglit_one "$OUT/piglit/serial" "$i" 2>>"$OUT/shell.log"; done
PIGLIT_SERIAL=$(elapsed "$start" "$(now)")
PIGLIT_PARALLEL=$(piglit_all "$OUT/piglit/parallel")
echo "piglit-compare: timing glassay (whole suite, then each family)"
GLASSAY_WALL=$(glassay_run "$OUT/glassay/all" "")
declare -A GLASSAY_FAMILY_WALL
for f in cubemap aniso dot3 stencil; do
    GLASSAY_FAMILY_WALL[$f]=$(glassay_run "$OUT/glassay/$f" "" --filter "$f.*")
done
LOAD_AFTER=$(cut -d' ' -f1 /proc/loadavg)

# --- faults -----------------------------------------------------------------------------------
if [ "$DO_FAULTS" -eq 1 ]; then
    if [ -n "$ONLY_FAULTS" ]; then
        FAULTS=$(tr ',' '\n' <<<"$ONLY_FAULTS")
    else
        # Harmless faults and markup in GL_RENDERER imitate no rendering bug: nothing to catch.
        FAULTS=$("$FAULTS_TOOL" --names | grep -v -e '^harmless-' -e '^markup-renderer$')
    fi
    n=$(wc -l <<<"$FAULTS")
    k=0
    for fault in $FAULTS; do
        k=$((k + 1))
        echo "piglit-compare: fault $k/$n: $fault"
        mkdir -p "$OUT/faults/$fault"
        # A hang costs --timeout per case it stops; no case takes seconds without one.
        glassay_run "$OUT/faults/$fault/glassay" "$fault" --timeout 15 >/dev/null
        piglit_all "$OUT/faults/$fault/piglit" "$fault" >/dev/null
    done
fi

SHADER_CACHE=warm
[ "${MESA_SHADER_CACHE_DISABLE:-}" != true ] || SHADER_CACHE=disabled
for f in cubemap aniso dot3 stencil; do declare "WALL_$f=${GLASSAY_FAMILY_WALL[$f]}"; done
# What the tables need besides the files, for --tables-only.
declare -p JOBS DATE CPU RENDERER GLVERSION LOAD_BEFORE LOAD_AFTER GLASSAY_WALL PIGLIT_SERIAL \
    PIGLIT_PARALLEL SHADER_CACHE WALL_cubemap WALL_aniso WALL_dot3 WALL_stencil >"$OUT/meta.sh"
else
    # shellcheck disable=SC1091  # written by an earlier run
    . "$OUT/meta.sh"
    DO_FAULTS=0
    [ ! -d "$OUT/faults" ] || DO_FAULTS=1
fi

# --- tables -----------------------------------------------------------------------------------
export PIGLIT_TESTS JOBS DATE CPU RENDERER GLVERSION LOAD_BEFORE LOAD_AFTER GLASSAY_WALL \
    PIGLIT_SERIAL PIGLIT_PARALLEL SHADER_CACHE WALL_cubemap WALL_aniso WALL_dot3 WALL_stencil
python3 - "$OUT" "$DOC" "$DO_FAULTS" <<'PY'
import json, os, re, sys
out, doc, do_faults = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
E = os.environ
tests = [l.split("|", 1) for l in E["PIGLIT_TESTS"].splitlines()]
jobs = E["JOBS"]

# Caught: a case or test that does not fail without the fault (pass, warn, skip) fails,
# crashes or times out under it.
NOT_FAILING = ("pass", "warn", "skip")
FAILING = ("fail", "crash", "timeout")

def piglit_results(d):
    return [open(f"{d}/{i}.result").read().strip() for i in range(1, len(tests) + 1)]

def piglit_times(d):
    return [float(open(f"{d}/{i}.time").read()) for i in range(1, len(tests) + 1)]

def glassay_cases(d):
    p = f"{d}/results.json"
    return {c["id"]: c for c in json.load(open(p))["cases"]} if os.path.exists(p) else {}

serial = piglit_times(f"{out}/piglit/serial")
base_piglit = piglit_results(f"{out}/piglit/serial")
base_glassay = glassay_cases(f"{out}/glassay/all")
fam_wall = {f: E["WALL_" + f] for f in ["cubemap", "aniso", "dot3", "stencil"]}

lines = []
lines.append(f"Measured {E['DATE']} on {os.cpu_count()} cores ({E['CPU']}), "
             f"{E['RENDERER']}, GL {E['GLVERSION']}; load average {E['LOAD_BEFORE']} before the "
             f"timings, {E['LOAD_AFTER']} after. glassay: `glassay run --backend osmesa --jobs {jobs} "
             f"--retries 0`; piglit: PIGLIT_PLATFORM=surfaceless_egl, each test with -auto -fbo, "
             f"{jobs} at a time (serial: one after another; per test in parentheses). "
             f"Mesa's shader cache: {E['SHADER_CACHE']}. Wall times in seconds.")
lines.append("")
lines.append("| family | glassay cases | glassay wall | piglit tests | piglit wall (serial) | piglit wall (parallel) |")
lines.append("|---|---:|---:|---|---:|---:|")
for fam in ["cubemap", "aniso", "dot3", "stencil"]:
    n = sum(1 for c in base_glassay.values() if c["feature"] == fam)
    idx = [i for i, (f, _) in enumerate(tests) if f == fam]
    names = ", ".join(f"`{tests[i][1]}` ({serial[i]:.2f} s, {base_piglit[i]})" for i in idx) or "none listed"
    s = sum(serial[i] for i in idx)
    lines.append(f"| {fam} | {n} | {fam_wall[fam]} | {names} | {s:.2f} | |" if idx else
                 f"| {fam} | {n} | {fam_wall[fam]} | {names} | | |")
lines.append(f"| **all** | {len(base_glassay)} | {E['GLASSAY_WALL']} | {len(tests)} tests | "
             f"{E['PIGLIT_SERIAL']} | {E['PIGLIT_PARALLEL']} |")

times = lines
lines = []
if do_faults:
    faults = sorted(os.listdir(f"{out}/faults"))
    rows, g_caught, p_caught = [], 0, 0
    for fault in faults:
        d = f"{out}/faults/{fault}"
        exit_code = open(f"{d}/glassay.exit").read().strip()
        cases = glassay_cases(f"{d}/glassay")
        broke = [i for i, c in cases.items()
                 if base_glassay.get(i, {}).get("status") in NOT_FAILING and c["status"] in FAILING]
        g = bool(broke) or exit_code == "3"
        pr = piglit_results(f"{d}/piglit")
        pbroke = [tests[i][1] for i in range(len(tests))
                  if base_piglit[i] in NOT_FAILING and pr[i] in FAILING]
        g_caught += g
        p_caught += bool(pbroke)
        gtext = (f"yes ({len(broke)} cases)" if broke else
                 "yes (no context: exit 3)" if exit_code == "3" else "no")
        ptext = "yes: " + ", ".join(f"`{t}` {pr[[x[1] for x in tests].index(t)]}" for t in pbroke) if pbroke else "no"
        rows.append(f"| `{fault}` | {gtext} | {ptext} |")
    lines.append(f"Measured {E['DATE']}, {E['RENDERER']}. Injected faults caught (`glassay-faults`, harmless ones left out): "
                 f"**glassay {g_caught} of {len(faults)}, piglit {p_caught} of {len(faults)}**. "
                 "A fault is caught when a case (a piglit test) that does not fail without it "
                 "(pass, warn, skip) fails, crashes or times out under it.")
    lines.append("")
    lines.append("| fault | glassay | piglit |")
    lines.append("|---|---|---|")
    lines += rows

text = open(doc).read() if os.path.exists(doc) else ""

def replace(text, name, lines):
    """The section between <!-- NAME: begin --> and <!-- NAME: end -->, added at the end."""
    table = "\n".join(lines) + "\n"
    print(table)
    begin, end = f"<!-- {name}: begin -->", f"<!-- {name}: end -->"
    if begin not in text:
        text += f"\n{begin}\n{end}\n"
    return re.sub(re.escape(begin) + ".*?" + re.escape(end),
                  lambda m: f"{begin}\n{table}{end}", text, flags=re.S)

text = replace(text, "piglit-compare-times", times)
if do_faults:  # a run with --no-faults keeps the last fault table
    text = replace(text, "piglit-compare-faults", lines)
open(doc, "w").write(text)
print(f"piglit-compare: wrote {doc}")
PY
