#!/usr/bin/env bash
# The frame of this tree against an earlier commit's, measured back to back on one machine
# (docs/benchmark.md, "Against an earlier tree"): builds the commit's medusa in a worktree, then
# alternates the two benches ROUNDS times with the same arguments, and compares the two rendered
# frames with the golden tolerance (at most 0.1% of pixels off by more than 5/255).
#
#   docs/tools/bench_against.sh [REV] [ROUNDS] [-- BENCH AND RENDER ARGUMENTS]
#   docs/tools/bench_against.sh b4fe7a8 2 -- --msaa 1
#
# REV defaults to b4fe7a8 (the tree issue 9 measured from), ROUNDS to 2; the arguments default to
# the default scene's wide shot at 1280x720. Each tree runs with one sample per pixel: --msaa 1 is
# added for a tree that has the option (one from before MSAA has none). Needs this tree built in
# build/ (./setup.sh) and OpenImageIO's idiff.
set -euo pipefail
cd "$(dirname "$0")/../.."
rev=${1:-b4fe7a8}
rounds=${2:-2}
shift $(( $# < 2 ? $# : 2 ))
[ "${1:-}" = "--" ] && shift
new=$PWD/build/medusa
[ -x "$new" ] || { echo "bench_against: $new is missing: run ./setup.sh first" >&2; exit 1; }
command -v idiff > /dev/null || { echo "bench_against: idiff (openimageio-tools) is missing" >&2; exit 1; }

work=$(mktemp -d)
trap 'git worktree remove --force "$work/tree" > /dev/null 2>&1 || true; rm -rf "$work"' EXIT
echo "== building $rev in $work/tree"
git worktree add --detach "$work/tree" "$rev" > /dev/null
cmake -S "$work/tree" -B "$work/tree/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/tree/build" --target medusa > "$work/build.log" || { tail -20 "$work/build.log"; exit 1; }
old=$work/tree/build/medusa

args=("$@")
[ ${#args[@]} -eq 0 ] && args=(--width 1280 --height 720)
# What a binary needs beyond `args`: one sample per pixel, and no option sweeps in its bench.
extra_for() {  # BINARY COMMAND
    "$1" "$2" --help | grep -q -- "--msaa" && printf '%s\n' --msaa 1
    [ "$2" = bench ] && "$1" bench --help | grep -q -- "--sweeps" && printf '%s\n' --sweeps none
    true
}
# Each tree runs from its own folder: the old one reads its own scenes and shaders.
run_bench() {  # BINARY SOURCE OUT.json
    local extra
    mapfile -t extra < <(extra_for "$1" bench)
    (cd "$2" && "$1" bench --frames 8 --warmup 2 "${args[@]}" "${extra[@]}" --json "$3" > "$3.txt")
}
run_render() {  # BINARY SOURCE OUT.png
    local extra
    mapfile -t extra < <(extra_for "$1" render)
    (cd "$2" && "$1" render "${args[@]}" "${extra[@]}" --out "$3" > /dev/null)
}
frame_ms() { python3 -c 'import json, sys; print("%.1f" % json.load(open(sys.argv[1]))["frame_ms_median"])' "$1"; }

for round in $(seq "$rounds"); do
    run_bench "$old" "$work/tree" "$work/old-$round.json"
    run_bench "$new" "$PWD" "$work/new-$round.json"
    echo "round $round: $rev $(frame_ms "$work/old-$round.json") ms, this tree $(frame_ms "$work/new-$round.json") ms"
done
python3 - "$work" "$rounds" "$rev" <<'PY'
import json, statistics, sys
work, rounds, rev = sys.argv[1], int(sys.argv[2]), sys.argv[3]
old = [json.load(open("%s/old-%d.json" % (work, r)))["frame_ms_median"] for r in range(1, rounds + 1)]
new = [json.load(open("%s/new-%d.json" % (work, r)))["frame_ms_median"] for r in range(1, rounds + 1)]
print("frame (median of the rounds' medians): %s %.1f ms, this tree %.1f ms: x%.2f faster"
      % (rev, statistics.median(old), statistics.median(new), statistics.median(old) / statistics.median(new)))
PY

run_render "$old" "$work/tree" "$work/old.png"
run_render "$new" "$PWD" "$work/new.png"
cp "$work/old.png" "${BENCH_AGAINST_KEEP:-$work}/against-$rev.png" 2> /dev/null || true
# BENCH_AGAINST_KEEP=DIR also keeps every round's bench JSON (for docs/tools/bench_chart.py).
[ -n "${BENCH_AGAINST_KEEP:-}" ] && cp "$work"/old-*.json "$work"/new-*.json "$BENCH_AGAINST_KEEP"/ 2> /dev/null || true
oiiotool "$work/old.png" --ch R,G,B -o "$work/a.png"
oiiotool "$work/new.png" --ch R,G,B -o "$work/b.png"
t=$(python3 -c 'print(5.5 / 255)')
if idiff -fail "$t" -failpercent 0.1 -warn "$t" -warnpercent 0.1 "$work/a.png" "$work/b.png" > "$work/idiff.txt"; then
    echo "images: within the golden tolerance"
else
    echo "images: differ beyond the golden tolerance:"
    grep -E "Mean|Max|pixels" "$work/idiff.txt" | sed 's/^/  /'
fi
