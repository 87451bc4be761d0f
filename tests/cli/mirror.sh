# A mirrored object (scale [-1, 1, 1]) renders the right way out: a sphere is symmetric, so the
# mirrored sphere's frame equals the plain one's (inside out, back-face culling shows its inside
# and about a fifth of the pixels differ). A shot looking straight down renders (up is -Z there).
. "$(dirname "$0")/lib.bash"
write_scene() {  # write_scene FILE SCALE_KEY
    cat >"$1" <<EOF
{"shots": [{"name": "a", "position": [0, 0.5, 3], "target": [0, 0, 0], "fov": 40},
           {"name": "down", "position": [0, 4, 0], "target": [0, 0, 0], "fov": 60}],
 "lights": [{"type": "directional", "direction": [1, -0.3, -0.5], "intensity": 3, "shadow": true}],
 "objects": [{"name": "floor", "mesh": {"generator": "floor", "params": {"size": 6, "uvRepeat": 6}}},
             {"name": "ball", "mesh": {"generator": "sphere"},
              "transform": {$2"translation": [0, 1, 0], "rotation": [0, 30, 0]}}]}
EOF
}
write_scene "$WORK/plain.json" ""
write_scene "$WORK/mirror.json" '"scale": [-1, 1, 1], '
for name in plain mirror; do
    "$MEDUSA" render --validation --msaa 1 --scene "$WORK/$name.json" --width 160 --height 90 \
        --out "$WORK/$name.png" || fail "render of the $name sphere exited $?"
done
image_matches "$WORK/plain.png" "$WORK/mirror.png" 2 || fail "the mirrored sphere differs from the plain one"
"$MEDUSA" render --validation --msaa 1 --scene "$WORK/plain.json" --shot down --width 160 --height 90 \
    --out "$WORK/down.png" || fail "render of the straight-down shot exited $?"
not_blank "$WORK/down.png" || fail "the straight-down frame is blank"
finish
