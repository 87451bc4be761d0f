# The Lee Perry-Smith head scan loads and renders (skipped when ../shared/assets is absent).
. "$(dirname "$0")/lib.bash"
glb="$MEDUSA_SHARED/assets/lee-perry-smith/LeePerrySmith.glb"
if [ ! -f "$glb" ]; then
    echo "skipped: $glb is absent (the shared assets are not part of the repository)"
    exit 77
fi
"$MEDUSA" render --validation --scene "$glb" --width 320 --height 320 --out "$WORK/head.png" || fail "render exited $?"
"$IMGDIFF" --not-blank "$WORK/head.png" || fail "the head frame is blank"
finish
