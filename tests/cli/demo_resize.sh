# The demo survives a window resize: the swapchain is recreated at the new size (the screenshot
# has it), with zero validation messages. The window is resized from outside with xdotool.
. "$(dirname "$0")/lib.bash"
command -v xvfb-run >/dev/null || { echo "xvfb-run is not installed"; exit 1; }
command -v xdotool >/dev/null || { echo "xdotool is not installed"; exit 1; }
cat > "$WORK/run.sh" <<SH
. "$MEDUSA_SOURCE/tests/cli/window.bash"
"$MEDUSA" demo --validation --scene "$MEDUSA_SOURCE/scenes/boa-demo.json" --frames 40 --screenshot "$WORK/resized.png" &
demo=\$!
window=\$(demo_window)
[ -n "\$window" ] && xdotool windowsize "\$window" 512 288
wait \$demo
SH
xvfb-run -a -s "-screen 0 1280x720x24" bash "$WORK/run.sh" || fail "demo exited $?"
size=$(python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$WORK/resized.png" 2>/dev/null)
[ "$size" = "512x288" ] || fail "screenshot is '$size', expected the resized 512x288"
not_blank "$WORK/resized.png" || fail "the screenshot after the resize is blank"
finish
