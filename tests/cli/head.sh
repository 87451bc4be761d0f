# The Lee Perry-Smith head scan: the .glb loads and renders directly, and as skin (its scene adds
# the albedo and normal maps) it matches the stored image. The head is looked for where the scene's
# "$ASSETS/" paths look: assets/lee-perry-smith/ (scenes/fetch-lee-perry-smith.sh puts it there),
# then ../shared/assets/lee-perry-smith/. Skipped when neither has it.
. "$(dirname "$0")/lib.bash"
glb=""
for dir in ${MEDUSA_ASSETS:+"$MEDUSA_ASSETS"} "$MEDUSA_SOURCE/assets" "$MEDUSA_SHARED/assets"; do
    if [ -z "$glb" ] && [ -f "$dir/lee-perry-smith/LeePerrySmith.glb" ]; then glb="$dir/lee-perry-smith/LeePerrySmith.glb"; fi
done
if [ -z "$glb" ]; then
    echo "skipped: LeePerrySmith.glb is in neither $MEDUSA_SOURCE/assets/lee-perry-smith/ nor" \
        "$MEDUSA_SHARED/assets/lee-perry-smith/ (scenes/fetch-lee-perry-smith.sh downloads it)"
    exit 77
fi
"$MEDUSA" render --validation --scene "$glb" --width 256 --height 256 --out "$WORK/glb.png" || fail "render of the .glb exited $?"
not_blank "$WORK/glb.png" || fail "the .glb frame is blank"

golden="$MEDUSA_SOURCE/tests/golden/skin-head-320.png"
"$MEDUSA" render --validation --scene "$MEDUSA_SOURCE/scenes/lee-perry-smith.json" --shot three-quarter \
    --width 320 --height 320 --out "$WORK/head.png" || fail "render of the head scene exited $?"
if [ -n "${MEDUSA_UPDATE_GOLDEN:-}" ]; then cp "$WORK/head.png" "$golden"; fi
image_matches "$WORK/head.png" "$golden" || fail "the head differs from $golden"

# The front shot at 640x640 with 4x MSAA once hung lavapipe: pixels whose centre lies past a sliver
# triangle gave the bump's texture gradients inf/NaN (glsl/bump/bump.glsl, bump_safe_gradient).
# Both skin methods; a hang fails here after two minutes instead of stalling the suite.
for method in texture screen; do
    timeout 120 "$MEDUSA" render --validation --scene "$MEDUSA_SOURCE/scenes/lee-perry-smith.json" --shot front \
        --width 640 --height 640 --skin-method "$method" --out "$WORK/front-$method.png" ||
        fail "the $method method's front shot at 640x640 exited $? (124: it hung)"
    not_blank "$WORK/front-$method.png" || fail "the $method method's front shot is blank"
done
finish
