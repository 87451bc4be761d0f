# Shader hot reload in the demo (R): with the shaders copied to a scratch MEDUSA_GLSL_DIR, a tap
# of r reloads them; after breaking tonemap.frag one reports its file:line and keeps rendering;
# after fixing it one reloads again; q then quits with exit 0 and zero validation messages. The pixels of a reload are
# checked by tests/gpu/test_hot_reload.cpp.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 1; }
cp -r "$MEDUSA_SOURCE/glsl" "$WORK/glsl"
tonemap="$WORK/glsl/base/tonemap.frag"
cp "$tonemap" "$WORK/tonemap.good"
line=$(($(wc -l < "$tonemap") + 1))
cat > "$WORK/run.sh" <<SH
. "$MEDUSA_SOURCE/tests/cli/window.bash"
export MEDUSA_GLSL_DIR="$WORK/glsl" MEDUSA_SHADER_CACHE="$WORK/cache"
timeout 180 "$MEDUSA" demo --validation --msaa 1 --scene "$MEDUSA_SOURCE/scenes/boa-demo.json" --frames 0 \
    > "$WORK/demo.log" 2>&1 &
demo=\$!
window=\$(demo_window)
[ -n "\$window" ] || { kill \$demo; exit 90; }
# wait_for N TEXT: until the demo has printed TEXT N times (a reload happens in the frame after
# the key). The window opens before the first renderer compiles the shaders: a first reload of the
# unchanged shaders shows that the frame loop runs.
wait_for() { for i in \$(seq 1 900); do [ "\$(grep -c "\$2" "$WORK/demo.log")" -ge \$1 ] && return; sleep 0.1; done; }
xdotool key --window "\$window" r
wait_for 1 "shaders reloaded"
echo "this is not glsl" >> "$tonemap"
xdotool key --window "\$window" r
wait_for 1 "shader reload failed"
cp "$WORK/tonemap.good" "$tonemap"
xdotool key --window "\$window" r
wait_for 2 "shaders reloaded"
xdotool key --window "\$window" q
wait \$demo
SH
xvfb-run -a -s "-screen 0 800x450x24" bash "$WORK/run.sh" > "$WORK/xvfb.log" 2>&1
code=$?
[ "$code" -eq 0 ] || fail "demo exited $code (124: it never quit): $(cat "$WORK/xvfb.log" "$WORK/demo.log")"
grep -q "shader reload failed" "$WORK/demo.log" || fail "no reload failure reported: $(cat "$WORK/demo.log")"
grep -q "base/tonemap.frag:$line:" "$WORK/demo.log" || fail "the failure does not name tonemap.frag:$line: $(cat "$WORK/demo.log")"
[ "$(grep -c "shaders reloaded" "$WORK/demo.log")" -eq 2 ] || fail "the fixed shader was not reloaded: $(cat "$WORK/demo.log")"
finish
