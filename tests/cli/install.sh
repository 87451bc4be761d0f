# `cmake --install` into a scratch prefix gives a program that runs from any folder without the
# source tree's help: bin/medusa finds share/medusa/glsl and share/medusa/scenes itself. With the
# share folder gone the error names every place looked at; --shader-dir and MEDUSA_GLSL_DIR
# point elsewhere.
. "$(dirname "$0")/lib.bash"
build=${MEDUSA_BUILD:-$(dirname "$MEDUSA")}
prefix="$WORK/prefix"
unset MEDUSA_GLSL_DIR
cmake --install "$build" --prefix "$prefix" > "$WORK/install.txt" 2>&1 || fail "cmake --install exited $?: $(cat "$WORK/install.txt")"
for f in bin/medusa lib/medusa/medusa_image_codec.so share/medusa/glsl/shared_types.h share/medusa/glsl/base/standard.frag \
    share/medusa/scenes/medusa.json share/medusa/scenes/lee-perry-smith.json; do
    [ -f "$prefix/$f" ] || fail "the install lacks $f"
done
[ -x "$prefix/bin/medusa" ] || fail "$prefix/bin/medusa is not executable"

mkdir "$WORK/elsewhere" && cd "$WORK/elsewhere" || exit 1
"$prefix/bin/medusa" render --out x.png --width 64 --height 64 --msaa 1 || fail "the installed medusa exited $?"
not_blank x.png || fail "the installed medusa's frame is blank"

# Without the image codec module (lib/medusa/): a PNG still renders (engine/png_writer.h needs no
# module), byte for byte the one rendered with it; an EXR fails with a message naming the places looked at,
# not the build tree, and no image is left behind.
mv "$prefix/lib/medusa/medusa_image_codec.so" "$WORK/codec.so"
"$prefix/bin/medusa" render --out nocodec.png --width 64 --height 64 --msaa 1 ||
    fail "without the codec module a PNG render exited $?"
cmp -s x.png nocodec.png || fail "the PNG rendered without the codec module is not the bytes of x.png"
expect_exit 1 "no image codec module.*looked in:" "$WORK/elsewhere/c.exr" -- \
    "$prefix/bin/medusa" render --out c.exr --width 64 --height 64 --msaa 1
grep -qF "$prefix/lib/medusa/medusa_image_codec.so (the installed layout)" "$WORK/log.txt" ||
    fail "the message does not name the installed module: $(cat "$WORK/log.txt")"
grep -q "build tree" "$WORK/log.txt" && fail "an installed program looked in the build tree"
mv "$WORK/codec.so" "$prefix/lib/medusa/medusa_image_codec.so"

# The default scene is the installed one: broken there, the message names it.
cp "$prefix/share/medusa/scenes/medusa.json" "$WORK/medusa.json"
echo "{" > "$prefix/share/medusa/scenes/medusa.json"
expect_exit 1 "$prefix/share/medusa/scenes/medusa.json" "$WORK/elsewhere/u.png" -- \
    "$prefix/bin/medusa" render --out u.png --width 64 --height 64 --msaa 1
cp "$WORK/medusa.json" "$prefix/share/medusa/scenes/medusa.json"

# Without share/: the message lists the places looked at; --shader-dir and MEDUSA_GLSL_DIR still work.
mv "$prefix/share" "$WORK/away"
expect_exit 1 "no shader folder found.*looked in:" "$WORK/elsewhere/y.png" -- \
    "$prefix/bin/medusa" render --scene "$WORK/away/medusa/scenes/medusa.json" --out y.png --width 64 --height 64 --msaa 1
for place in "$prefix/bin/glsl (next to the executable)" "$prefix/share/medusa/glsl (the installed layout)"; do
    grep -qF "$place" "$WORK/log.txt" || fail "the message does not name $place: $(cat "$WORK/log.txt")"
done
grep -q "source tree" "$WORK/log.txt" && fail "an installed program looked in the source tree"
"$prefix/bin/medusa" render --shader-dir "$WORK/away/medusa/glsl" --scene "$WORK/away/medusa/scenes/medusa.json" \
    --out z.png --width 64 --height 64 --msaa 1 || fail "--shader-dir: exited $?"
MEDUSA_GLSL_DIR="$WORK/away/medusa/glsl" "$prefix/bin/medusa" render --scene "$WORK/away/medusa/scenes/medusa.json" \
    --out w.png --width 64 --height 64 --msaa 1 || fail "MEDUSA_GLSL_DIR: exited $?"
expect_exit 1 "$WORK/nowhere.*--shader-dir.*does not exist" "$WORK/elsewhere/v.png" -- \
    "$prefix/bin/medusa" render --shader-dir "$WORK/nowhere" --out v.png --width 64 --height 64 --msaa 1
finish
