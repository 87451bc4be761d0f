# The sequence (medusa render --sequence / --time, bench --sequence): frames written by a sequence
# equal the same times rendered alone, the run is validation-clean and its progress ends at 100%;
# bad times and a missing ffmpeg are clear errors that leave nothing behind.
. "$(dirname "$0")/lib.bash"
size=(--width 160 --height 90)

# t = i / 0.4: frames 0, 3 and 6 are t = 0, 7.5 and 15 s exactly.
"$MEDUSA" render --validation "${size[@]}" --sequence "$WORK/seq" --fps 0.4 --to 15.1 >"$WORK/seq.log" 2>&1 ||
    fail "render --sequence exited $?: $(cat "$WORK/seq.log")"
grep -q "wrote 7 frames" "$WORK/seq.log" || fail "no 'wrote 7 frames' in: $(cat "$WORK/seq.log")"
tr '\r' '\n' <"$WORK/seq.log" | grep -E "\] [0-9]+/[0-9]+ frames" | tail -1 | grep -q "7/7 frames (100%)" ||
    fail "the progress does not end at 7/7 (100%): $(tr '\r' '\n' <"$WORK/seq.log" | tail -3)"
[ "$(ls "$WORK/seq" | wc -l)" -eq 7 ] || fail "expected 7 files in the sequence folder: $(ls -a "$WORK/seq")"
ls -a "$WORK/seq" | grep -q partial && fail "a partial frame was left behind"
for pair in "0 00000" "7.5 00003" "15 00006"; do
    set -- $pair
    "$MEDUSA" render --validation "${size[@]}" --time "$1" --out "$WORK/alone-$1.png" >/dev/null ||
        fail "render --time $1 exited $?"
    image_matches "$WORK/seq/frame-$2.png" "$WORK/alone-$1.png" 0 0 || fail "t = $1 alone differs from frame $2"
done
image_matches "$WORK/seq/frame-00003.png" "$WORK/seq/frame-00006.png" 0 0 >/dev/null &&
    fail "frames at 7.5 s and 15 s are the same image: nothing moved"

# Bad input: each an error naming the problem, with no folder or file left behind.
expect_exit 1 'needs a scene with a "sequence"' "$WORK/still.png" -- \
    "$MEDUSA" render --scene "$MEDUSA_SOURCE/scenes/skin-demo.json" --time 1 --out "$WORK/still.png"
expect_exit 1 "--time 99 is outside the sequence" "$WORK/late.png" -- \
    "$MEDUSA" render --time 99 --out "$WORK/late.png"
expect_exit 1 "must be after --from" "$WORK/backwards" -- \
    "$MEDUSA" render --sequence "$WORK/backwards" --from 10 --to 5
# --shot with --time: that still shot's camera, the animation at that time (at 0 s the rest pose).
"$MEDUSA" render "${size[@]}" --shot wide --time 0 --out "$WORK/wide-at-0.png" >/dev/null || fail "--shot --time exited $?"
"$MEDUSA" render "${size[@]}" --out "$WORK/wide.png" >/dev/null || fail "render exited $?"
image_matches "$WORK/wide-at-0.png" "$WORK/wide.png" 0 0 || fail "--shot wide --time 0 differs from the still shot"
touch "$WORK/a-file"
expect_exit 1 "is not a folder" - -- "$MEDUSA" render --sequence "$WORK/a-file"
expect_exit 1 "--video needs ffmpeg, which is not on PATH" "$WORK/noffmpeg" -- \
    env PATH=/nonexistent "$MEDUSA" render --sequence "$WORK/noffmpeg" --video "$WORK/v.mp4"

if command -v ffmpeg >/dev/null; then
    "$MEDUSA" render "${size[@]}" --sequence "$WORK/video" --fps 2 --from 7 --to 8 --video "$WORK/v.mp4" >/dev/null 2>&1 ||
        fail "render --video exited $?"
    [ -s "$WORK/v.mp4" ] || fail "no video written"
else
    echo "ffmpeg is not installed: the video encoding itself is not checked here"
fi

# bench --sequence: one row per shot, with the texture-space saving against scale 1.
"$MEDUSA" bench --sequence --frames 1 "${size[@]}" --json "$WORK/seq.json" >"$WORK/bench.log" 2>&1 ||
    fail "bench --sequence exited $?: $(cat "$WORK/bench.log")"
python3 - "$WORK/seq.json" "$MEDUSA_SOURCE/scenes/medusa.json" <<'PY' || fail "bench --sequence JSON"
import json, re, sys
out = json.load(open(sys.argv[1]))
text = re.sub(r"//.*", "", open(sys.argv[2]).read())
names = [s["name"] for s in json.loads(text)["sequence"]["shots"]]
assert [s["shot"] for s in out["shots"]] == names, (out["shots"], names)
for s in out["shots"]:
    assert s["frame_ms_median"] > 0 and s["texture_space_ms_median_at_scale_1"] > 0, s
    assert s["texture_space_saved"] < 1, s
far = [s for s in out["shots"] if s["shot"] == "far"][0]
assert far["texture_space_saved"] > 0.3, far
PY
finish
