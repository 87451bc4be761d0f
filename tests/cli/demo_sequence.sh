# The demo plays the default scene's sequence: it says so, names the first shot, pauses on a tap
# of Space, steps one frame (1/24 s) on Right while paused, frees the camera on a shot key (2) and
# takes the sequence's back on C at the same time, plays again on Space, and quits on q with
# exit 0 and zero validation messages. The window is shrunk to keep lavapipe's frames short.
# A second run from --time 7.9 for a few frames crosses into the next shot by the wall clock.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 1; }
log="$WORK/demo.log"
cat > "$WORK/run.sh" <<SH
. "$MEDUSA_SOURCE/tests/cli/window.bash"
timeout 90 "$MEDUSA" demo --validation --msaa 1 --frames 0 > "$log" 2>&1 &
demo=\$!
window=\$(demo_window)
[ -n "\$window" ] || { kill \$demo; exit 90; }
xdotool windowsize "\$window" 320 180
# wait_for TEXT: until the demo has printed TEXT (the key takes effect in the next frame).
wait_for() { for i in \$(seq 1 600); do grep -q "\$1" "$log" && return; sleep 0.1; done; }
wait_for "shot establishing"
xdotool key --window "\$window" space
wait_for "paused at"
xdotool key --window "\$window" Right
wait_for "step to"
xdotool key --window "\$window" 2
wait_for "free camera"
xdotool key --window "\$window" c
wait_for "the sequence's camera"
xdotool key --window "\$window" space
wait_for "playing at"
xdotool key --window "\$window" q
wait \$demo
SH
xvfb-run -a -s "-screen 0 800x450x24" bash "$WORK/run.sh" > "$WORK/xvfb.log" 2>&1
code=$?
[ "$code" -eq 0 ] || fail "demo exited $code (124: it never quit): $(cat "$WORK/xvfb.log" "$log")"
for line in "playing sequence \(6 shots, 28.0 s\)" "shot establishing \(0\) at t = 0.000 s" "paused at t = " \
    "step to t = " "free camera at t = " "the sequence's camera at t = " "playing at t = "; do
    grep -qE "medusa: $line" "$log" || fail "no '$line' in: $(cat "$log")"
done
# The step is one frame of 24 fps from where it paused.
paused=$(sed -n 's/.*paused at t = \([0-9.]*\) s/\1/p' "$log" | head -1)
stepped=$(sed -n 's/.*step to t = \([0-9.]*\) s/\1/p' "$log" | head -1)
python3 -c "import sys; sys.exit(abs(float(sys.argv[2]) - float(sys.argv[1]) - 1 / 24) > 0.002)" \
    "${paused:-nan}" "${stepped:-nan}" || fail "paused at '$paused', stepped to '$stepped': not 1/24 s on"
# Paused, the camera switches leave the time where the step put it.
for line in "free camera" "the sequence's camera"; do
    grep -q "medusa: $line at t = $stepped s" "$log" || fail "'$line' not at t = $stepped: $(cat "$log")"
done
grep -q "validation reported" "$log" && fail "validation messages: $(cat "$log")"

# --frames with --time: time still follows the wall clock, from push-in across 8 s into closeup.
xvfb-run -a -s "-screen 0 800x450x24" "$MEDUSA" demo --validation --msaa 1 --time 7.9 --frames 3 \
    > "$WORK/frames.log" 2>&1 || fail "demo --time 7.9 --frames 3 exited $?: $(cat "$WORK/frames.log")"
grep -q "medusa: shot push-in (1) at t = 7.900 s" "$WORK/frames.log" || fail "no push-in at 7.9: $(cat "$WORK/frames.log")"
grep -q "medusa: shot closeup (2) at t = " "$WORK/frames.log" || fail "no closeup after 8 s: $(cat "$WORK/frames.log")"
finish
