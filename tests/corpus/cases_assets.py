"""Bad glTF files and images."""
import json

from corpus import Case, glb, gltf_object, png_header, scene, sphere, triangle_buffers, triangle_gltf


def cases():
    nan = float("nan")
    big_count = triangle_gltf(patch=lambda d: d["accessors"][0].update(count=200000000))
    return [
        Case("accessor-count-huge", 1, r"tri\.glb.*POSITION.*(count|past the end)", {
            "scene.json": scene([gltf_object("tri.glb")]),
            "tri.glb": glb({k: v for k, v in big_count.items()} | {"buffers": [{"byteLength": 96}]}, triangle_buffers())}),
        Case("png-header-huge", 1, r"big\.png.*30000", {
            "scene.json": scene([sphere(material={"type": "standard", "baseColorTexture": "big.png"})]),
            "big.png": png_header(30000, 30000)}),
        Case("uri-parent", 1, r"tri\.gltf.*\.\./", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": json.dumps(triangle_gltf(uri="../../../../etc/passwd"))}),
        Case("uri-absolute", 1, r"tri\.gltf.*/etc/passwd", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": json.dumps(triangle_gltf(uri="/etc/passwd"))}),
        Case("nan-position", 1, r"tri\.gltf.*POSITION", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": json.dumps(triangle_gltf(triangle_buffers(positions=[(0, 0, 0), (nan, 0, 0), (0, 1, 0)])))}),
        Case("nan-texcoord", 1, r"tri\.gltf.*TEXCOORD_0", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": json.dumps(triangle_gltf(triangle_buffers(uvs=[(0, 0), (nan, 0), (0, 1)])))}),
        Case("component-type-5130", 1, r"tri\.gltf.*componentType.*5130", {
            "scene.json": scene([gltf_object("tri.gltf")]),
            "tri.gltf": json.dumps(triangle_gltf(patch=lambda d: d["accessors"][0].update(componentType=5130)))}),
        Case("corrupt-jpeg", 1, r"bad\.jpg", {
            "scene.json": scene([sphere(material={"type": "standard", "baseColorTexture": "bad.jpg"})]),
            "bad.jpg": bytes.fromhex("ffd8ffe000104a46494600010100000100010000ffdb004300") + b"\x08" * 64 + b"\xff\xd9"}),
    ]
