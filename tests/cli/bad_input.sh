# Bad input: each gives its message and exit code, and no output file is left half-written.
. "$(dirname "$0")/lib.bash"
out="$WORK/out/frame.png"
mkdir -p "$WORK/out"

expect_exit 1 "missing.json.*not found" "$out" -- "$MEDUSA" render --scene "$WORK/missing.json" --out "$out"

printf '{\n  "shots": [\n    {"name": "a",, }\n  ]\n}\n' > "$WORK/malformed.json"
expect_exit 1 "malformed.json.*line 3" "$out" -- "$MEDUSA" render --scene "$WORK/malformed.json" --out "$out"

cat > "$WORK/badkey.json" <<'JSON'
{"shots": [{"name": "a", "position": [0, 0, 3], "target": [0, 0, 0]}],
 "objects": [{"name": "x", "mesh": {"generator": "sphere"}, "material": {"type": "velvet"}}]}
JSON
expect_exit 1 "badkey.json.*objects\[0\]\.material\.type" "$out" -- "$MEDUSA" render --scene "$WORK/badkey.json" --out "$out"

# A truncated .glb: the head of a valid binary glTF header and nothing else.
printf 'glTF\x02\x00\x00\x00\x00\x10\x00\x00' > "$WORK/truncated.glb"
expect_exit 1 "truncated.glb" "$out" -- "$MEDUSA" render --scene "$WORK/truncated.glb" --out "$out"

# A glTF without normals, and one whose texture is not an image.
b64_triangle="AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"  # 3 vec3 positions
cat > "$WORK/nonormals.gltf" <<JSON
{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,$b64_triangle"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]}]}
JSON
expect_exit 1 "nonormals.gltf.*NORMAL" "$out" -- "$MEDUSA" render --scene "$WORK/nonormals.gltf" --out "$out"

echo "this is not an image" > "$WORK/notanimage.png"
cat > "$WORK/badtexture.json" <<'JSON'
{"shots": [{"name": "a", "position": [0, 0, 3], "target": [0, 0, 0]}],
 "objects": [{"name": "x", "mesh": {"generator": "sphere"},
              "material": {"type": "standard", "baseColorTexture": "notanimage.png"}}]}
JSON
expect_exit 1 "notanimage.png" "$out" -- "$MEDUSA" render --scene "$WORK/badtexture.json" --out "$out"

# A shader with a syntax error: the message names the file and the line.
cp -r "$MEDUSA_SOURCE/glsl" "$WORK/glsl"
sed -i '0,/void main()/s//void main() syntax error here/' "$WORK/glsl/base/standard.frag"
line=$(grep -n "syntax error here" "$WORK/glsl/base/standard.frag" | cut -d: -f1)
expect_exit 1 "standard.frag:$line" "$out" -- env MEDUSA_GLSL_DIR="$WORK/glsl" MEDUSA_SHADER_CACHE="$WORK/cache" \
    "$MEDUSA" render --out "$out" --width 64 --height 64

# An output folder that does not exist: the render fails cleanly, naming it.
expect_exit 1 "nowhere" - -- "$MEDUSA" render --out "$WORK/nowhere/frame.png" --width 64 --height 64

# --msaa 8 on a device without 8-sample attachments (lavapipe has 1 and 4): a message naming the
# option and what the device has, and no image. Where the device has 8, the image is rendered.
if "$MEDUSA" render --msaa 8 --width 64 --height 64 --out "$out" > "$WORK/msaa8.txt" 2>&1; then
    [ -s "$out" ] || fail "--msaa 8 succeeded without an image"
    rm -f "$out"
else
    grep -qE -- "--msaa 8: .*supports .* samples" "$WORK/msaa8.txt" || fail "--msaa 8 message: $(cat "$WORK/msaa8.txt")"
    [ ! -e "$out" ] || fail "--msaa 8 left $out behind"
fi
expect_exit 2 "--msaa.*not one of 1, 4, 8" "$out" -- "$MEDUSA" render --msaa 2 --out "$out"

# A device that does not exist.
expect_exit 1 "no-such-gpu" "$out" -- "$MEDUSA" render --device no-such-gpu --out "$out"
finish
