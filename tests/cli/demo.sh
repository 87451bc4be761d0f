# The demo runs under Xvfb for a few frames with zero validation messages, with two frames in
# flight (the default) and with one; its screenshot is not blank, and it ends with its frame rate.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
xvfb-run -a -s "-screen 0 800x450x24" "$MEDUSA" demo --validation --frames 3 --screenshot "$WORK/demo.png" \
    > "$WORK/demo.txt" || fail "demo exited $?"
not_blank "$WORK/demo.png" || fail "the demo screenshot is blank"
grep -qE "^medusa: 3 frames in .* frames/s.*, 2 in flight$" "$WORK/demo.txt" || fail "no frame rate: $(cat "$WORK/demo.txt")"
xvfb-run -a -s "-screen 0 800x450x24" "$MEDUSA" demo --validation --frames 3 --frames-in-flight 1 \
    > "$WORK/demo1.txt" || fail "demo --frames-in-flight 1 exited $?"
grep -qE "^medusa: 3 frames in .*, 1 in flight$" "$WORK/demo1.txt" || fail "no frame rate: $(cat "$WORK/demo1.txt")"
# An --msaa the device lacks stops the demo before its first frame, with the render's message.
if ! xvfb-run -a -s "-screen 0 800x450x24" "$MEDUSA" demo --msaa 8 --frames 1 > "$WORK/msaa8.txt" 2>&1; then
    grep -qE -- "--msaa 8: .*supports" "$WORK/msaa8.txt" || fail "demo --msaa 8 message: $(cat "$WORK/msaa8.txt")"
fi
finish
