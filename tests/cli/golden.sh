# The default scene renders with zero validation messages, is not blank, matches the stored
# image (at most 0.1% of pixels off by more than 5/255), and two runs give the same image.
. "$(dirname "$0")/lib.bash"
golden="$MEDUSA_SOURCE/tests/golden/medusa-wide-480x270.png"
for run in 1 2; do
    "$MEDUSA" render --validation --width 480 --height 270 --out "$WORK/run$run.png" || fail "render run $run exited $?"
done
"$IMGDIFF" --not-blank "$WORK/run1.png" || fail "the default frame is blank"
"$IMGDIFF" "$WORK/run1.png" "$WORK/run2.png" --threshold 0 --fraction 0 || fail "two runs differ"
if [ -n "${MEDUSA_UPDATE_GOLDEN:-}" ]; then cp "$WORK/run1.png" "$golden"; fi
"$IMGDIFF" "$WORK/run1.png" "$golden" || fail "the default frame differs from $golden"
finish
