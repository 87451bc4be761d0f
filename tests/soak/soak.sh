#!/usr/bin/env bash
# Soak test (not in CI's default run; docs/engine.md has its figures): the demo under Xvfb with
# validation for FRAMES frames (default 10000) while xdotool resizes its window RESIZES times
# (default 100, sizes from 1x1 to 640x360, with unmaps standing in for minimize: Xvfb has no
# window manager to iconify a window). RSS is sampled once a second; the test passes when the
# demo exits 0 (no validation message) and RSS grew less than 5% from the end of warm-up (the
# first tenth of the samples) to the end.
# Usage: tests/soak/soak.sh MEDUSA [SCENE] ; FRAMES=... RESIZES=... override the counts.
set -euo pipefail
medusa=$(realpath "$1")
# The crystal scene by default: on lavapipe the default scene takes about 0.5 s a frame, so
# 10,000 of its frames would take hours; the frame loop, swapchain and graph are the same code.
scene=${2:-$(dirname "$0")/../../scenes/crystal-demo.json}
frames=${FRAMES:-10000}
resizes=${RESIZES:-100}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$work/xdg}
mkdir -p -m 700 "$XDG_RUNTIME_DIR"

window_lib=$(realpath "$(dirname "$0")/../cli/window.bash")
cat > "$work/drive.sh" <<SH
set -u
. "$window_lib"
"$medusa" demo --validation --msaa 1 --scene "$scene" --frames $frames > "$work/demo.log" 2>&1 &
demo=\$!
window=\$(demo_window)
[ -n "\$window" ] || { echo "soak: no demo window"; kill \$demo; exit 1; }
xdotool windowsize "\$window" 320 180
sizes=(1x1 320x180 64x36 640x360 2x200 200x2 160x90 unmap 480x270 96x54)
start=\$(date +%s)
resized=0
while kill -0 \$demo 2>/dev/null; do
    grep VmRSS /proc/\$demo/status 2>/dev/null | awk '{print \$2}' >> "$work/rss.txt"
    if [ \$resized -lt $resizes ]; then
        size=\${sizes[\$((resized % \${#sizes[@]}))]}
        if [ "\$size" = unmap ]; then
            xdotool windowunmap "\$window"; sleep 0.5; xdotool windowmap "\$window"
        else
            xdotool windowsize "\$window" \${size%x*} \${size#*x}
        fi
        resized=\$((resized + 1))
    fi
    sleep 1
done
wait \$demo
echo \$? > "$work/demo.rc"
echo \$((\$(date +%s) - start)) > "$work/seconds"
echo \$resized > "$work/resized"
SH
xvfb-run -a -s "-screen 0 1280x720x24" bash "$work/drive.sh"
rc=$(cat "$work/demo.rc")
python3 - "$work/rss.txt" "$rc" "$(cat "$work/seconds")" "$(cat "$work/resized")" "$frames" <<'PY'
import sys
rss = [int(x) for x in open(sys.argv[1]).read().split()]
rc, seconds, resized, frames = int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
warm = rss[max(1, len(rss) // 10) - 1]
end = rss[-1]
growth = (end - warm) / warm
print(f"soak: {frames} frames in {seconds} s, {resized} resizes, exit {rc}; RSS {rss[0] / 1024:.1f} MiB at start, "
      f"{warm / 1024:.1f} after warm-up, {max(rss) / 1024:.1f} peak, {end / 1024:.1f} at the end: "
      f"growth {100 * growth:+.2f}% (limit 5%)")
sys.exit(0 if rc == 0 and growth < 0.05 else 1)
PY
status=$?
[ "$rc" -eq 0 ] || { echo "soak: the demo exited $rc"; tail -20 "$work/demo.log"; }
exit $status
