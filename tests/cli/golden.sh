# Whole frames against stored images (at most 0.1% of pixels off by more than 5/255), with zero
# validation messages: the default scene (also rendered twice, which must give the same image)
# and the skin bust. Set MEDUSA_UPDATE_GOLDEN=1 to store new images after an intended change.
. "$(dirname "$0")/lib.bash"
golden="$MEDUSA_SOURCE/tests/golden"

# check_frame NAME ARGS...: renders with ARGS, checks it is not blank and matches golden/NAME.png.
check_frame() {
    local name=$1
    shift
    "$MEDUSA" render --validation "$@" --out "$WORK/$name.png" || fail "render of $name exited $?"
    not_blank "$WORK/$name.png" || fail "$name is blank"
    if [ -n "${MEDUSA_UPDATE_GOLDEN:-}" ]; then cp "$WORK/$name.png" "$golden/$name.png"; fi
    image_matches "$WORK/$name.png" "$golden/$name.png" || fail "$name differs from $golden/$name.png"
}

check_frame medusa-wide-480x270 --width 480 --height 270
"$MEDUSA" render --width 480 --height 270 --out "$WORK/again.png" > /dev/null || fail "second render exited $?"
image_matches "$WORK/medusa-wide-480x270.png" "$WORK/again.png" 0 0 || fail "two runs differ"
check_frame skin-bust-320 --scene "$MEDUSA_SOURCE/scenes/skin-demo.json" --width 320 --height 320
finish
