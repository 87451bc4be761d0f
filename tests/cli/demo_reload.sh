# Shader hot reload in the demo (R): with the shaders copied to a scratch MEDUSA_GLSL_DIR, a tap
# of r after breaking tonemap.frag reports its file:line and keeps rendering; a tap after fixing
# it reloads; q then quits with exit 0 and zero validation messages. The pixels of a reload are
# checked by tests/gpu/test_hot_reload.cpp.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 1; }
cp -r "$MEDUSA_SOURCE/glsl" "$WORK/glsl"
tonemap="$WORK/glsl/base/tonemap.frag"
cp "$tonemap" "$WORK/tonemap.good"
line=$(($(wc -l < "$tonemap") + 1))
cat > "$WORK/run.sh" <<SH
export MEDUSA_GLSL_DIR="$WORK/glsl" MEDUSA_SHADER_CACHE="$WORK/cache"
timeout 120 "$MEDUSA" demo --validation --msaa 1 --scene "$MEDUSA_SOURCE/scenes/boa-demo.json" --frames 0 &
demo=\$!
for i in \$(seq 1 300); do
    window=\$(xdotool search --name '^medusa\$' 2>/dev/null | head -1)
    [ -n "\$window" ] && break
    sleep 0.1
done
[ -n "\$window" ] || { kill \$demo; exit 90; }
sleep 2
echo "this is not glsl" >> "$tonemap"
xdotool key --window "\$window" r
sleep 5
cp "$WORK/tonemap.good" "$tonemap"
xdotool key --window "\$window" r
sleep 5
xdotool key --window "\$window" q
wait \$demo
SH
xvfb-run -a -s "-screen 0 800x450x24" bash "$WORK/run.sh" > "$WORK/demo.log" 2>&1
code=$?
[ "$code" -eq 0 ] || fail "demo exited $code (124: it never quit): $(cat "$WORK/demo.log")"
grep -q "shader reload failed" "$WORK/demo.log" || fail "no reload failure reported: $(cat "$WORK/demo.log")"
grep -q "base/tonemap.frag:$line:" "$WORK/demo.log" || fail "the failure does not name tonemap.frag:$line: $(cat "$WORK/demo.log")"
grep -q "shaders reloaded" "$WORK/demo.log" || fail "the fixed shader was not reloaded: $(cat "$WORK/demo.log")"
finish
