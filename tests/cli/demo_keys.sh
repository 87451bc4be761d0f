# Keys reach the demo however long a frame takes: a normal tap of q, or of Esc, sent with xdotool
# (press and release well inside one lavapipe frame) closes it, exit 0, with zero validation
# messages. --frames 0 runs until closed; a 60 s timeout catches a demo that never saw the key.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 1; }
for key in q Escape; do
    cat > "$WORK/run.sh" <<SH
. "$MEDUSA_SOURCE/tests/cli/window.bash"
timeout 60 "$MEDUSA" demo --validation --msaa 1 --scene "$MEDUSA_SOURCE/scenes/boa-demo.json" --frames 0 &
demo=\$!
window=\$(demo_window)
[ -n "\$window" ] || { kill \$demo; exit 90; }
sleep 2  # a few frames in, so that the tap lands mid-frame
xdotool key --window "\$window" $key
wait \$demo
SH
    xvfb-run -a -s "-screen 0 800x450x24" bash "$WORK/run.sh"
    code=$?
    [ "$code" -eq 0 ] || fail "demo after a tap of $key exited $code (124: it never quit)"
done
finish
