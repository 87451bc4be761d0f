"""Bad scene files: structure, numbers, keys, materials, cameras."""
from corpus import Case, nested, scene, sphere

SHOT = {"name": "a", "position": [0, 0, 3], "target": [0, 0, 0]}


def shot(**kw):
    s = dict(SHOT)
    s.update(kw)
    return [s]


def cases():
    deep = nested(100000)
    return [
        # Deep nesting where a number is expected: rejected with the key path, no stack overflow.
        Case("deep-shot-position", 1, r"scene\.json.*shots\[0\]\.position",
             {"scene.json": '{"shots": [{"name": "a", "position": ' + deep + ', "target": [0, 0, 0]}]}'}),
        Case("deep-mesh-param", 1, r"scene\.json.*objects\[0\]\.mesh\.params\.segments",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "objects": '
                            '[{"name": "x", "mesh": {"generator": "sphere", "params": {"segments": ' + deep + '}}}]}'}),
        Case("deep-skin-key", 1, r"scene\.json.*objects\[0\]\.material\.mmPerUnit",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "objects": '
                            '[{"name": "x", "mesh": {"generator": "sphere"}, "material": {"type": "skin", '
                            '"mmPerUnit": ' + deep + '}}]}'}),
        Case("deep-boa-key", 1, r"scene\.json.*objects\[0\]\.material",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "objects": '
                            '[{"name": "x", "mesh": {"generator": "sphere"}, "material": {"type": "boa", '
                            '"scaleSpacing": ' + deep + '}}]}'}),
        # Numbers that reach the GPU are finite and bounded.
        Case("huge-camera", 1, r"shots\[0\]\.position", {"scene.json": scene(shots=shot(position=[0, 0, 1e38]))}),
        Case("huge-translation", 1, r"objects\[0\]\.transform\.translation",
             {"scene.json": scene([sphere(transform={"translation": [1e300, 0, 0]})])}),
        Case("huge-light-color", 1, r"lights\[0\]\.color",
             {"scene.json": scene(lights=[{"type": "directional", "direction": [0, -1, 0], "color": [1e308, 1, 1]}])}),
        Case("number-overflow", 1, r"scene\.json.*(line 1|shots\[0\]\.fov).*(out of range|too large|overflow)",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0], "fov": 1e400}]}'}),
        Case("segments-overflow", 1, r"objects\[0\]\.mesh\.params\.segments.*18446744073709551615",
             {"scene.json": scene([sphere(mesh={"generator": "sphere", "params": {"segments": 18446744073709551615}})])}),
        Case("long-array-echo", 1, r"shots\[0\]\.position",
             {"scene.json": scene(shots=shot(position=list(range(1000000))))}),
        Case("unknown-skin-key", 1, r"objects\[0\]\.material\.mmPerUnitt",
             {"scene.json": scene([sphere(material={"type": "skin", "mmPerUnitt": 1000})])}),
    ]
