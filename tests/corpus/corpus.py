"""The bad-input corpus: each case is made by code here (no committed blobs), run as
`medusa ARGS` in a folder of its own, and must exit with its code, print its message and leave
the folder as it found it (no output image, no temporary file, no new folder)."""
import base64
import json
import re
import struct
from dataclasses import dataclass, field

# The render every scene case runs unless it says otherwise: small, one sample, the default shot.
RENDER = ["render", "--scene", "scene.json", "--out", "out/frame.png", "--width", "160", "--height", "90",
          "--msaa", "1", "--validation"]


@dataclass
class Case:
    name: str                      # unique; also the case's folder name
    code: int                      # expected exit code
    message: str                   # a regular expression the output must contain
    files: dict = field(default_factory=dict)   # name -> str or bytes, written into the folder first
    args: list = field(default_factory=lambda: list(RENDER))
    max_output: int = 4000         # no message echoes a whole value back


def scene(objects=None, shots=None, lights=None, **top):
    """A scene file's text: one shot looking at the origin unless `shots` is given."""
    doc = {"shots": shots if shots is not None else [{"name": "a", "position": [0, 0, 3], "target": [0, 0, 0]}]}
    if lights is not None:
        doc["lights"] = lights
    if objects is not None:
        doc["objects"] = objects
    doc.update(top)
    return json.dumps(doc)


def sphere(name="x", **extra):
    obj = {"name": name, "mesh": {"generator": "sphere"}}
    obj.update(extra)
    return obj


def gltf_object(uri, name="g", **extra):
    obj = {"name": name, "mesh": {"gltf": uri}}
    obj.update(extra)
    return obj


def triangle_buffers(positions=None, normals=None, uvs=None, indices=None):
    """Little-endian float32 attribute data of one triangle (and optional uint16 indices)."""
    positions = positions if positions is not None else [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    normals = normals if normals is not None else [(0, 0, 1)] * len(positions)
    uvs = uvs if uvs is not None else [(0, 0), (1, 0), (0, 1)][:len(positions)]
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    data += b"".join(struct.pack("<3f", *n) for n in normals)
    data += b"".join(struct.pack("<2f", *t) for t in uvs)
    if indices is not None:
        data += b"".join(struct.pack("<H", i) for i in indices)
        data += b"\0" * (-len(data) % 4)
    return data


def triangle_gltf(data=None, uri=None, count=3, index_count=None, patch=None, embed=True):
    """A glTF document (dict) of one triangle primitive over `data` (triangle_buffers()).
    `patch(doc)` may change it after it is built; `uri` overrides the buffer's uri."""
    data = data if data is not None else triangle_buffers()
    n = count
    doc = {
        "asset": {"version": "2.0"},
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}]}],
        "buffers": [{"byteLength": len(data)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 12 * n},
            {"buffer": 0, "byteOffset": 12 * n, "byteLength": 12 * n},
            {"buffer": 0, "byteOffset": 24 * n, "byteLength": 8 * n},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
        ],
    }
    if index_count is not None:
        doc["bufferViews"].append({"buffer": 0, "byteOffset": 32 * n, "byteLength": 2 * index_count})
        doc["accessors"].append({"bufferView": 3, "componentType": 5123, "count": index_count, "type": "SCALAR"})
        doc["meshes"][0]["primitives"][0]["indices"] = 3
    if uri is not None:
        doc["buffers"][0]["uri"] = uri
    elif embed:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    if patch:
        patch(doc)
    return doc


def glb(doc, data):
    """A binary glTF container of `doc` (dict, no buffer uri) and its BIN chunk `data`."""
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    data = bytes(data) + b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(data), 0x004E4942) + data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def nested(depth, leaf="1"):
    """JSON text of `depth` nested arrays around `leaf`."""
    return "[" * depth + leaf + "]" * depth


def png_header(width, height):
    """The first bytes of a PNG file (signature and IHDR) claiming `width` x `height`, no pixels."""
    import zlib
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    return b"\x89PNG\r\n\x1a\n" + struct.pack(">I", len(ihdr)) + chunk + struct.pack(">I", zlib.crc32(chunk))


def expect(name, code, message, **kw):
    return Case(name, code, message, **kw)


def check_unique(cases):
    seen = set()
    for c in cases:
        assert re.fullmatch(r"[a-z0-9-]+", c.name), c.name
        assert c.name not in seen, c.name
        seen.add(c.name)
