"""Bad scene files: structure, numbers, keys, materials, cameras."""
from corpus import RENDER, Case, nested, scene, sphere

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
    ] + nesting_cases(deep) + number_cases() + integer_cases() + echo_cases() + key_cases() + sequence_cases()


def sequence_cases():
    def seq(*shots):
        return {"shots": list(shots)}

    def sshot(name, duration, **kw):
        s = {"name": name, "duration": duration, "keys": [{"time": 0, "shot": "a"}]}
        s.update(kw)
        return s

    bust = {"name": "b", "mesh": {"generator": "bust"}}
    return [
        Case("sequence-overlap", 1, r"sequence\.shots\[1\]\.start: overlaps shot 'one'",
             {"scene.json": scene(sequence=seq(sshot("one", 4), sshot("two", 2, start=3)))}),
        Case("sequence-negative-duration", 1, r"sequence\.shots\[0\]\.duration",
             {"scene.json": scene(sequence=seq(sshot("one", -1)))}),
        Case("sequence-unknown-still-shot", 1, r"sequence\.shots\[0\]\.keys\[0\].*'nope'",
             {"scene.json": scene(sequence=seq({"name": "one", "duration": 2, "keys": [{"time": 0, "shot": "nope"}]}))}),
        Case("animation-unknown-target", 1, r"objects\[0\]\.animation\.weights.*unknown morph target 'grin'",
             {"scene.json": scene([dict(bust, animation={"weights": {"keys": [[0, {"grin": 1}]]}})])}),
        Case("time-without-sequence", 1, r'scene\.json: --time needs a scene with a "sequence"',
             {"scene.json": scene()}, args=RENDER + ["--time", "1"]),
        Case("time-past-the-end", 1, r"--time 9 is outside the sequence \(0 to 4 s\)",
             {"scene.json": scene(sequence=seq(sshot("one", 4)))}, args=RENDER + ["--time", "9"]),
    ]


DEEP = "nested deeper than 64 levels"


def with_value(path_text, value_text):
    """`path_text` (a scene's text) with `value_text` spliced in verbatim for the placeholder "@"."""
    return path_text.replace('"@"', value_text)


def nesting_cases(deep):
    shots = '{"shots": [{"name": "a", "position": [0,0,3], "target": "@"}]}'
    light = '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "lights": "@"}'
    obj = ('{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], '
           '"objects": [{"name": "x", "mesh": {"generator": "sphere"}, "transform": {"scale": "@"}}]}')
    tex = ('{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "objects": [{"name": "x", '
           '"mesh": {"generator": "sphere"}, "material": {"type": "standard", "baseColorTexture": '
           '{"generator": "checker", "params": {"colorA": "@"}}}}]}')
    skin_option = '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0], "skinDetailScale": "@"}]}'
    objects_deep = '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}], "objects": ' + deep + '}'
    return [
        Case("deep-shot-target", 1, r"scene\.json:1:\d+: shots\[0\]\.target\[0\].*" + DEEP,
             {"scene.json": with_value(shots, deep)}),
        Case("deep-lights", 1, r"scene\.json:1:\d+: lights\[0\].*" + DEEP, {"scene.json": with_value(light, deep)}),
        Case("deep-scale", 1, r"scene\.json:1:\d+: objects\[0\]\.transform\.scale.*" + DEEP,
             {"scene.json": with_value(obj, deep)}),
        Case("deep-texture-param", 1, r"scene\.json:1:\d+: objects\[0\]\.material\.baseColorTexture\.params.*" + DEEP,
             {"scene.json": with_value(tex, deep)}),
        Case("deep-shot-option", 1, r"scene\.json:1:\d+: shots\[0\]\.skinDetailScale.*" + DEEP,
             {"scene.json": with_value(skin_option, deep)}),
        Case("deep-objects", 1, r"scene\.json:1:\d+: objects\[0\].*" + DEEP, {"scene.json": objects_deep}),
        Case("deep-objects-of-objects", 1, r"scene\.json:1:\d+: .*" + DEEP,
             {"scene.json": '{"shots": [], "x": ' + '{"a": ' * 100000 + '1' + '}' * 100000 + '}'}),
        # The root, "shots", the shot and 62 arrays: 65 levels; 61 arrays (64 levels) parse.
        Case("deep-65-levels", 1, r"scene\.json:1:\d+: shots\[0\]\.position\[0\].*" + DEEP,
             {"scene.json": '{"shots": [{"name": "a", "target": [0,0,0], "position": ' + nested(62) + '}]}'}),
        Case("deep-64-levels-parses", 1, r"scene\.json: shots\[0\]\.position: expected an array of 3 numbers",
             {"scene.json": '{"shots": [{"name": "a", "target": [0,0,0], "position": ' + nested(61) + '}]}'}),
    ]


def number_cases():
    def light(**kw):
        base = {"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0]}
        base.update(kw)
        return [base]

    def obj_transform(**kw):
        return scene([sphere(transform=kw)])

    coord = r"expected an array of 3 numbers in \[-1e\+06, 1e\+06\]"
    return [
        Case("huge-target", 1, r"scene\.json: shots\[0\]\.target: " + coord + r", got \[0, 10000000\.0, 0\]",
             {"scene.json": scene(shots=shot(target=[0, 1e7, 0]))}),
        Case("huge-fov", 1, r"scene\.json: shots\[0\]\.fov: expected a number in \[0\.001, 179\], got 1e\+300",
             {"scene.json": scene(shots=shot(fov=1e300))}),
        Case("huge-spot-position", 1, r"scene\.json: lights\[0\]\.position: " + coord,
             {"scene.json": scene(lights=light(position=[0, -1e30, 0]))}),
        Case("huge-light-direction", 1, r"scene\.json: lights\[0\]\.direction: " + coord,
             {"scene.json": scene(lights=light(direction=[1e300, -1e300, 0]))}),
        Case("huge-light-intensity", 1, r"scene\.json: lights\[0\]\.intensity: expected a number in \[0, 1e\+06\]",
             {"scene.json": scene(lights=light(intensity=1e38))}),
        Case("zero-light-direction", 1, r"scene\.json: lights\[0\]\.direction: direction must not be zero",
             {"scene.json": scene(lights=light(direction=[0, 0, 0]))}),
        Case("huge-rotation", 1, r"scene\.json: objects\[0\]\.transform\.rotation: expected an array of 3 numbers",
             {"scene.json": obj_transform(rotation=[0, 1e30, 0])}),
        Case("huge-scale", 1, r"scene\.json: objects\[0\]\.transform\.scale: expected a number in \[-1e\+06, 1e\+06\]",
             {"scene.json": obj_transform(scale=1e200)}),
        Case("tiny-scale", 1, r"scene\.json: objects\[0\]\.transform\.scale: expected magnitudes in",
             {"scene.json": obj_transform(scale=[1, 1e-30, 1])}),
        Case("huge-sky-color", 1, r"scene\.json: environment\.zenith: expected an array of 3 numbers in \[0, 1e\+06\]",
             {"scene.json": scene(environment={"type": "sky", "zenith": [1e308, 0, 0]})}),
        Case("huge-sun-intensity", 1, r"scene\.json: environment\.sunIntensity: expected a number in \[0, 1e\+06\]",
             {"scene.json": scene(environment={"type": "sky", "sunIntensity": 1e100})}),
        Case("huge-environment-intensity", 1, r"scene\.json: environment\.intensity: expected a number",
             {"scene.json": scene(environment={"type": "sky", "intensity": 1e9})}),
        Case("huge-exposure", 1, r"scene\.json: exposure: expected a number in \[0\.0001, 10000\], got 1e\+300",
             {"scene.json": scene(exposure=1e300)}),
        Case("huge-base-color", 1, r"scene\.json: objects\[0\]\.material\.baseColor: expected an array of 3 numbers",
             {"scene.json": scene([sphere(material={"type": "standard", "baseColor": [1, 1, 1e300]})])}),
        Case("huge-skin-mm", 1, r"scene\.json: objects\[0\]\.material\.mmPerUnit: expected a number in \(0, 1e\+09\]",
             {"scene.json": scene([sphere(material={"type": "skin", "mmPerUnit": 1e300})])}),
        Case("huge-crystal-distance", 1, r"scene\.json: objects\[0\]\.material\.attenuationDistance: expected a number",
             {"scene.json": scene([sphere(material={"type": "crystal", "attenuationColor": [0.5, 0.5, 0.5],
                                                     "attenuationDistance": 1e30})])}),
        Case("huge-uv-scale", 1, r"scene\.json: objects\[0\]\.material\.uvScale: expected numbers in \(0, 1e\+06\]",
             {"scene.json": scene([sphere(material={"type": "boa", "uvScale": [1, 1e20]})])}),
        Case("huge-mesh-radius", 1, r"scene\.json: objects\[0\]\.mesh\.params\.radius: expected a number in",
             {"scene.json": scene([sphere(mesh={"generator": "sphere", "params": {"radius": 1e300}})])}),
        Case("overflow-position", 1, r"scene\.json:1:\d+: shots\[0\]\.position\[2\]: number out of range: -1e999",
             {"scene.json": '{"shots": [{"name": "a", "position": [0, 0, -1e999], "target": [0,0,0]}]}'}),
        Case("overflow-line-3", 1, r"scene\.json:3:\d+: lights\[0\]\.intensity: number out of range: 2E\+500",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0]}],\n'
                            '"lights": [{"type": "directional", "direction": [0,-1,0],\n "intensity": 2E+500}]}'}),
        Case("nan-literal", 1, r"scene\.json:1:\d+: JSON syntax error",
             {"scene.json": scene(shots=shot(fov=float("nan")))}),
        Case("overflow-long-literal", 1, r"scene\.json:1:\d+: shots\[0\]\.fov: number out of range: 9{40}\.\.\. ",
             {"scene.json": '{"shots": [{"name": "a", "position": [0,0,3], "target": [0,0,0], "fov": ' +
                            "9" * 400 + '}]}'}),
    ]


def integer_cases():
    def sphere_params(**params):
        return scene([sphere(mesh={"generator": "sphere", "params": params})])

    return [
        Case("rings-int64-min", 1, r"objects\[0\]\.mesh\.params\.rings: expected a whole number in .*got -9223372036854775808",
             {"scene.json": sphere_params(rings=-9223372036854775808)}),
        Case("segments-fraction", 1, r"objects\[0\]\.mesh\.params\.segments: expected a whole number .*got 3\.5",
             {"scene.json": sphere_params(segments=3.5)}),
        Case("texture-size-huge", 1, r"objects\[0\]\.material\.baseColorTexture\.params\.size.*got 18446744073709551615",
             {"scene.json": scene([sphere(material={"type": "standard", "baseColorTexture": {
                 "generator": "checker", "params": {"size": 18446744073709551615}}})])}),
        Case("boa-orders-huge", 1, r"objects\[0\]\.material\.orders: expected a whole number in \[1, 16\], got 18446744073709551615",
             {"scene.json": scene([sphere(material={"type": "boa", "orders": 18446744073709551615})])}),
        Case("crystal-bounces-fraction", 1, r"objects\[0\]\.material\.bounces: expected a whole number in .*got 2\.5",
             {"scene.json": scene([sphere(material={"type": "crystal", "bounces": 2.5})])}),
    ]


def echo_cases():
    long_list = list(range(200000))
    return [
        Case("long-target-echo", 1, r"shots\[0\]\.target: expected an array of 3 numbers.*more\)\]",
             {"scene.json": scene(shots=shot(target=long_list))}, max_output=600),
        Case("long-color-echo", 1, r"lights\[0\]\.color: expected an array of 3 numbers.*more\)\]",
             {"scene.json": scene(lights=[{"type": "directional", "direction": [0, -1, 0], "color": long_list}])},
             max_output=600),
        Case("long-param-echo", 1, r"objects\[0\]\.mesh\.params\.radius: expected a number.*more\)\]",
             {"scene.json": scene([sphere(mesh={"generator": "sphere", "params": {"radius": long_list}})])},
             max_output=600),
        Case("long-skin-value-echo", 1, r"objects\[0\]\.material\.mixRatio: expected a number in \[0, 1\], got \"a{30}",
             {"scene.json": scene([sphere(material={"type": "skin", "mixRatio": "a" * 1000000})])}, max_output=600),
        Case("long-unknown-key", 1, r"shots\[0\]\.b{40}\.\.\.: unknown key",
             {"scene.json": scene(shots=[dict(SHOT, **{"b" * 1000000: 1})])}, max_output=600),
        Case("long-material-type", 1, r"objects\[0\]\.material\.type: unknown material type 'c{40}\.\.\.'",
             {"scene.json": scene([sphere(material={"type": "c" * 1000000})])}, max_output=600),
        Case("long-duplicate-name", 1, r"objects\[1\]\.name: duplicate object name 'd{40}\.\.\.'",
             {"scene.json": scene([sphere(name="d" * 1000000), sphere(name="d" * 1000000)])}, max_output=600),
        Case("long-shot-option-echo", 1, r"shots\[0\]\.skinDetailScale: must be .*got \"e{30}",
             {"scene.json": scene(shots=shot(skinDetailScale="e" * 1000000))}, max_output=600),
    ]


def key_cases():
    return [
        Case("unknown-standard-key", 1, r"scene\.json: objects\[0\]\.material\.shininess: unknown key for a standard material",
             {"scene.json": scene([sphere(material={"type": "standard", "shininess": 3})])}),
        Case("unknown-boa-key", 1, r"scene\.json: objects\[0\]\.material\.scaleSpacing: unknown key for a boa material",
             {"scene.json": scene([sphere(material={"type": "boa", "scaleSpacing": 3})])}),
        Case("unknown-crystal-key", 1, r"scene\.json: objects\[0\]\.material\.dispersion: unknown key for a crystal material",
             {"scene.json": scene([sphere(material={"type": "crystal", "dispersion": 0.1})])}),
        Case("duplicate-shot-name", 1, r"scene\.json: shots\[1\]\.name: duplicate shot name 'a'",
             {"scene.json": scene(shots=[SHOT, SHOT])}),
        Case("wrong-type-position", 1, r"scene\.json: shots\[0\]\.position: expected an array of 3 numbers.*got \"up\"",
             {"scene.json": scene(shots=shot(position="up"))}),
        Case("wrong-type-intensity", 1, r"scene\.json: lights\[0\]\.intensity: expected a number, got array",
             {"scene.json": scene(lights=[{"type": "directional", "direction": [0, -1, 0], "intensity": [1]}])}),
    ]

