# The demo runs under Xvfb for a few frames with zero validation messages; its screenshot is not blank.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
xvfb-run -a -s "-screen 0 800x450x24" "$MEDUSA" demo --validation --frames 3 --screenshot "$WORK/demo.png" \
    || fail "demo exited $?"
"$IMGDIFF" --not-blank "$WORK/demo.png" || fail "the demo screenshot is blank"
finish
