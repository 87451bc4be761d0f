# The Lee Perry-Smith head scan: the .glb loads and renders directly, and as skin (its scene adds
# the albedo and normal maps) it matches the stored image. Skipped when ../shared/assets is absent.
. "$(dirname "$0")/lib.bash"
glb="$MEDUSA_SHARED/assets/lee-perry-smith/LeePerrySmith.glb"
if [ ! -f "$glb" ]; then
    echo "skipped: $glb is absent (the shared assets are not part of the repository)"
    exit 77
fi
"$MEDUSA" render --validation --scene "$glb" --width 256 --height 256 --out "$WORK/glb.png" || fail "render of the .glb exited $?"
not_blank "$WORK/glb.png" || fail "the .glb frame is blank"

golden="$MEDUSA_SOURCE/tests/golden/skin-head-320.png"
"$MEDUSA" render --validation --scene "$MEDUSA_SOURCE/scenes/lee-perry-smith.json" --shot three-quarter \
    --width 320 --height 320 --out "$WORK/head.png" || fail "render of the head scene exited $?"
if [ -n "${MEDUSA_UPDATE_GOLDEN:-}" ]; then cp "$WORK/head.png" "$golden"; fi
image_matches "$WORK/head.png" "$golden" || fail "the head differs from $golden"
finish
