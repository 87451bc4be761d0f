"""Bad glTF files and images."""
import base64
import json
import struct
import zlib

from corpus import Case, glb, gltf_object, png_header, scene, sphere, triangle_buffers, triangle_gltf

NAN = float("nan")
INF = float("inf")


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_claiming(width, height):
    """A PNG whose IHDR claims `width` x `height`, with a short valid IDAT and an IEND: a decoder
    that trusted the header would really try to decode it."""
    return png_header(width, height) + png_chunk(b"IDAT", zlib.compress(b"\0" * 64)) + png_chunk(b"IEND", b"")


def small_png(size=4):
    row = b"\0" + b"\x80\x40\x20" * size
    return png_header(size, size) + png_chunk(b"IDAT", zlib.compress(row * size)) + png_chunk(b"IEND", b"")


def jpeg_segment(marker, payload):
    return b"\xff" + bytes([marker]) + struct.pack(">H", len(payload) + 2) + payload


def grey_jpeg(width, height, truncate=False):
    """A baseline greyscale JPEG of flat blocks: each 8x8 block is two one-bit Huffman codes (DC
    difference 0, end of block). `truncate` keeps half the scan and drops the end marker."""
    one_code = bytes([1] + [0] * 15) + b"\x00"  # one code of length 1, for symbol 0
    header = (b"\xff\xd8" + jpeg_segment(0xDB, b"\x00" + b"\x01" * 64) +
              jpeg_segment(0xC0, struct.pack(">BHHB", 8, height, width, 1) + b"\x01\x11\x00") +
              jpeg_segment(0xC4, b"\x00" + one_code) + jpeg_segment(0xC4, b"\x10" + one_code) +
              jpeg_segment(0xDA, b"\x01\x01\x00\x00\x3f\x00"))
    blocks = ((width + 7) // 8) * ((height + 7) // 8)
    scan = b"\x00" * (2 * blocks // 8) + (b"\x3f" if blocks % 4 else b"")
    return header + (scan[:len(scan) // 2] if truncate else scan + b"\xff\xd9")


def textured(image):
    return scene([sphere(material={"type": "standard", "baseColorTexture": image})])


def gltf_case(name, message, doc=None, files=None, **kw):
    """A case rendering tri.gltf (the triangle_gltf() document, or `doc`)."""
    content = {"scene.json": scene([gltf_object("tri.gltf")]),
               "tri.gltf": json.dumps(doc if doc is not None else triangle_gltf(**kw))}
    content.update(files or {})
    return Case(name, 1, message, content)


def glb_case(name, message, data):
    return Case(name, 1, message, {"scene.json": scene([gltf_object("tri.glb")]), "tri.glb": data})


def binary_triangle(patch=None, data=None):
    """tri.glb's bytes: the triangle in a BIN chunk, `patch(doc)` applied to the document."""
    data = data if data is not None else triangle_buffers()
    doc = triangle_gltf(data, embed=False)
    doc["buffers"] = [{"byteLength": len(data)}]
    if patch:
        patch(doc)
    return glb(doc, data)


def accessor(index, **changes):
    return lambda d: d["accessors"][index].update(changes)


def with_tangents(tangents):
    """A triangle document with a TANGENT accessor over `tangents` (four floats each)."""
    data = triangle_buffers() + b"".join(struct.pack("<4f", *t) for t in tangents)

    def patch(d):
        d["bufferViews"].append({"buffer": 0, "byteOffset": 96, "byteLength": 16 * len(tangents)})
        d["accessors"].append({"bufferView": 3, "componentType": 5126, "count": len(tangents), "type": "VEC4"})
        d["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = 3
    return triangle_gltf(data, patch=patch)


def with_image(uri):
    """A triangle document whose material's base colour is the image at `uri`."""
    def patch(d):
        d["images"] = [{"uri": uri}]
        d["textures"] = [{"source": 0}]
        d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        d["meshes"][0]["primitives"][0]["material"] = 0
    return triangle_gltf(patch=patch)


def empty_primitive(d):
    d["accessors"][0]["count"] = 0
    d["accessors"][1]["count"] = 0
    d["accessors"][2]["count"] = 0


def cube_faces(sizes):
    files = {f"f{i}.png": small_png(s) for i, s in enumerate(sizes)}
    env = {"type": "cube", "faces": [f"f{i}.png" for i in range(len(sizes))]}
    files["scene.json"] = scene([sphere()], environment=env)
    return files


def cases():
    good = triangle_glb = binary_triangle()
    huge_count = binary_triangle(accessor(0, count=200000000))
    huge_count_12 = binary_triangle(accessor(0, count=10 ** 12))
    json_length = struct.unpack_from("<I", good, 12)[0]
    return [
        # Containers.
        glb_case("glb-truncated", r"tri\.glb: GLB: the header's length \d+ runs past the end of the file \(40 bytes\)",
                 triangle_glb[:40]),
        glb_case("glb-tiny", r"tri\.glb: GLB: the file is 8 bytes", triangle_glb[:8]),
        glb_case("glb-bad-magic", r"tri\.glb: GLB: the magic is not 'glTF'", b"glTX" + good[4:]),
        glb_case("glb-bad-version", r"tri\.glb: GLB: version 1 \(expected 2\)", good[:4] + struct.pack("<I", 1) + good[8:]),
        glb_case("glb-chunk-past-end", r"tri\.glb: GLB: chunk 0's length \d+ runs past the end of the file",
                 good[:12] + struct.pack("<I", json_length + 100000) + good[16:]),
        glb_case("glb-bin-chunk-past-end", r"tri\.glb: GLB: chunk 1's length 4096 runs past",
                 good[:20 + json_length] + struct.pack("<I", 4096) + good[24 + json_length:]),
        glb_case("glb-length-past-end", r"tri\.glb: GLB: the header's length \d+ runs past the end",
                 good[:8] + struct.pack("<I", len(good) + 4096) + good[12:]),
        # Accessors and bufferViews checked before anything is allocated.
        glb_case("accessor-count-huge", r"tri\.glb.*mesh 'tri' primitive 0 POSITION.*200000000.*past", huge_count),
        glb_case("accessor-count-1e12", r"tri\.glb.*POSITION.*1000000000000.*past", huge_count_12),
        gltf_case("accessor-past-view", r"tri\.gltf.*NORMAL.*claims 4 elements.*holds 36", patch=accessor(1, count=4)),
        gltf_case("accessor-offset-past-view", r"tri\.gltf.*TEXCOORD_0.*byteOffset 20.*past",
                  patch=accessor(2, byteOffset=20)),
        gltf_case("view-past-buffer", r"tri\.gltf.*bufferView 0 .*runs past the end of buffer 0 \(96 bytes\)",
                  patch=lambda d: d["bufferViews"][0].update(byteLength=1000)),
        gltf_case("view-stride-small", r"tri\.gltf.*POSITION.*byteStride 4 is invalid",
                  patch=lambda d: d["bufferViews"][0].update(byteStride=4)),
        gltf_case("accessor-missing", r"tri\.gltf.*NORMAL: accessor 9 does not exist",
                  patch=lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=9)),
        gltf_case("accessor-no-view", r"tri\.gltf.*POSITION.*no bufferView",
                  patch=lambda d: d["accessors"][0].pop("bufferView")),
        gltf_case("component-type-5130", r"tri\.gltf.*componentType 5130 is not allowed for POSITION "
                  r"\(expected 5126 FLOAT\)", patch=accessor(0, componentType=5130)),
        gltf_case("component-type-uint-normal", r"tri\.gltf.*componentType 5125 is not allowed for NORMAL",
                  patch=accessor(1, componentType=5125)),
        gltf_case("accessor-type-vec2-position", r"tri\.gltf.*type VEC2 is not allowed for POSITION \(expected VEC3\)",
                  patch=accessor(0, type="VEC2")),
        gltf_case("accessor-sparse", r"tri\.gltf.*POSITION.*sparse",
                  patch=accessor(0, sparse={"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                                            "values": {"bufferView": 0}})),
        gltf_case("missing-normal", r"tri\.gltf.*has no NORMAL",
                  patch=lambda d: d["meshes"][0]["primitives"][0]["attributes"].pop("NORMAL")),
        gltf_case("missing-texcoord", r"tri\.gltf.*has no TEXCOORD_0",
                  patch=lambda d: d["meshes"][0]["primitives"][0]["attributes"].pop("TEXCOORD_0")),
        gltf_case("index-out-of-range", r"tri\.gltf.*indices: index 7 at element 2 is out of range \(3 vertices\)",
                  data=triangle_buffers(indices=[0, 1, 7]), index_count=3),
        gltf_case("indices-not-triangles", r"tri\.gltf.*multiple of 3",
                  data=triangle_buffers(indices=[0, 1]), index_count=2),
        # Non-finite and huge values.
        gltf_case("nan-position", r"tri\.gltf.*mesh 'tri' primitive 0 POSITION: element 1 is not finite",
                  data=triangle_buffers(positions=[(0, 0, 0), (NAN, 0, 0), (0, 1, 0)])),
        gltf_case("inf-position", r"tri\.gltf.*POSITION: element 2 is not finite",
                  data=triangle_buffers(positions=[(0, 0, 0), (1, 0, 0), (0, INF, 0)])),
        gltf_case("nan-normal", r"tri\.gltf.*NORMAL: element 0 is not finite",
                  data=triangle_buffers(normals=[(NAN, 0, 1), (0, 0, 1), (0, 0, 1)])),
        gltf_case("nan-texcoord", r"tri\.gltf.*TEXCOORD_0: element 1 is not finite",
                  data=triangle_buffers(uvs=[(0, 0), (NAN, 0), (0, 1)])),
        gltf_case("nan-tangent", r"tri\.gltf.*TANGENT: element 2 is not finite",
                  doc=with_tangents([(1, 0, 0, 1), (1, 0, 0, 1), (1, 0, 0, NAN)])),
        gltf_case("huge-position", r"tri\.gltf.*POSITION: element 1 .*limit of 1e6",
                  data=triangle_buffers(positions=[(0, 0, 0), (1e7, 0, 0), (0, 1, 0)])),
        # Empty primitives: skipped with a warning; a file of nothing else fails.
        gltf_case("all-primitives-empty", r"tri\.gltf.*primitive 0 has no triangles.*\n.*tri\.gltf.*every primitive "
                  r"is empty", patch=empty_primitive),
        gltf_case("zero-indices", r"tri\.gltf.*every primitive is empty",
                  data=triangle_buffers(indices=[]), index_count=0),
        # References stay inside the glTF's folder.
        gltf_case("uri-parent", r"tri\.gltf: uri '\.\./\.\./\.\./\.\./etc/passwd' leaves the glTF's folder; "
                  r"references are confined to it", uri="../../../../etc/passwd"),
        gltf_case("uri-absolute", r"tri\.gltf: uri '/etc/passwd' is an absolute path; references are confined",
                  uri="/etc/passwd"),
        gltf_case("uri-encoded-parent", r"tri\.gltf: uri '\.\./\.\./etc/passwd' leaves the glTF's folder",
                  uri="%2e%2e/%2e%2e/etc/passwd"),
        gltf_case("image-uri-parent", r"tri\.gltf: uri '\.\./secret\.png' leaves the glTF's folder",
                  doc=with_image("../secret.png")),
        gltf_case("image-uri-absolute", r"tri\.gltf: uri '/etc/passwd' is an absolute path",
                  doc=with_image("/etc/passwd")),
        gltf_case("image-embedded-huge", r"tri\.gltf: image\[0\].*30000x30000.*limit of 16384",
                  doc=with_image("data:image/png;base64," + base64.b64encode(png_claiming(30000, 30000)).decode())),
        gltf_case("image-in-folder-huge", r"big\.png.*30000x30000", doc=with_image("big.png"),
                  files={"big.png": png_claiming(30000, 30000)}),
        # Images.
        Case("png-header-huge", 1, r"big\.png: image is 30000x30000, larger than the limit of 16384 a side",
             {"scene.json": textured("big.png"), "big.png": png_claiming(30000, 30000)}),
        Case("png-too-many-pixels", 1, r"wide\.png: image is 16384x16385",
             {"scene.json": textured("wide.png"), "wide.png": png_claiming(16384, 16385)}),
        Case("png-truncated", 1, r"cut\.png", {"scene.json": textured("cut.png"), "cut.png": small_png(64)[:60]}),
        Case("png-bad-crc", 1, r"crc\.png",
             {"scene.json": textured("crc.png"), "crc.png": small_png()[:-20] + b"\0\0\0\0" + small_png()[-16:]}),
        Case("corrupt-jpeg", 1, r"bad\.jpg", {
            "scene.json": textured("bad.jpg"),
            "bad.jpg": bytes.fromhex("ffd8ffe000104a46494600010100000100010000ffdb004300") + b"\x08" * 64 + b"\xff\xd9"}),
        Case("jpeg-truncated", 1, r"cut\.jpg: cannot read image pixels \(JPEG error: Premature end",
             {"scene.json": textured("cut.jpg"), "cut.jpg": grey_jpeg(64, 64, truncate=True)}),
        Case("corrupt-exr", 1, r"bad\.exr", {
            "scene.json": scene([sphere()], environment={"type": "equirect", "image": "bad.exr"}),
            "bad.exr": b"\x76\x2f\x31\x01\x02\x00\x00\x00" + b"channels\0chlist\0" + b"\xff" * 40}),
        Case("text-as-png", 1, r"notes\.png", {"scene.json": textured("notes.png"), "notes.png": "just some text\n"}),
        Case("equirect-missing", 1, r"sky\.exr", {
            "scene.json": scene([sphere()], environment={"type": "equirect", "image": "sky.exr"})}),
        Case("cube-five-faces", 1, r"scene\.json.*faces.*expected 6 images", cube_faces([4] * 5)),
        # glTF JSON nested deeply: rejected before tinygltf's recursive parser sees it.
        Case("gltf-deep-nesting", 1, r"tri\.gltf:1:[0-9]+: .*nested deeper than 64 levels", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": '{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}"}),
        Case("glb-deep-nesting", 1, r"tri\.glb:1:[0-9]+: .*nested deeper than 64 levels", {
            "scene.json": scene([gltf_object("tri.glb")]),
            "tri.glb": glb({"asset": {"version": "2.0"}, "extras": json.loads("[" * 100 + "]" * 100)}, b"")}),
        Case("cube-mismatched-faces", 1, r"f3\.png.*cube map faces must be square and of one size",
             cube_faces([4, 4, 4, 8, 4, 4])),
    ]
