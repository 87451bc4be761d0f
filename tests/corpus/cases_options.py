"""Bad command lines: usage errors exit 2 (the option parser's), bad files and devices exit 1."""
from corpus import RENDER, Case, scene, sphere


def render(*changes, base=None):
    """RENDER with each (option, value) of `changes` replaced or, when value is None, removed."""
    args = list(base or RENDER)
    for option, value in changes:
        if option in args:
            at = args.index(option)
            del args[at:at + 2]
        if value is not None:
            args += [option, value]
    return args


def cases():
    ok = {"scene.json": scene([sphere()])}
    broken = {"scene.json": "{"}
    return [
        Case("unknown-option", 2, r"--bogus", ok, RENDER + ["--bogus"]),
        Case("no-command", 2, r"(subcommand|command)", ok, []),
        Case("width-too-small", 2, r"--width", ok, render(("--width", "5"))),
        Case("width-not-a-number", 2, r"--width", ok, render(("--width", "wide"))),
        Case("height-too-large", 2, r"--height", ok, render(("--height", "100000"))),
        Case("msaa-bad", 2, r"--msaa", ok, render(("--msaa", "3"))),
        Case("skin-method-bad", 2, r"--skin-method: 'volume' is not one of texture, screen", ok,
             render(("--skin-method", "volume"))),
        Case("sss-samples-bad", 2, r"--sss-samples: '12' is not one of 11, 17, 25", ok, render(("--sss-samples", "12"))),
        Case("shot-unknown", 1, r"scene\.json: no shot 'nope'", ok, render(("--shot", "nope"))),
        Case("device-unknown", 1, r"NoSuchGpu", ok, render(("--device", "NoSuchGpu"))),
        Case("out-bad-extension", 2, r"--out.*frame\.jpg.*\.png or \.exr", ok, render(("--out", "out/frame.jpg"))),
        Case("out-empty", 2, r"--out.*empty file name", ok, render(("--out", ""))),
        # F.PNG passes the option check: the run goes on to fail on the scene, not on the name.
        Case("out-upper-case-extension", 1, r"scene\.json", broken, render(("--out", "out/F.PNG"))),
        Case("out-upper-case-exr", 1, r"scene\.json", broken, render(("--out", "out/F.EXR"))),
        Case("out-folder-missing", 1, r"missing/f\.png: --out folder 'missing' does not exist", ok,
             render(("--out", "missing/f.png"))),
        Case("out-is-folder", 1, r"out/x\.png: --out names a folder", dict(ok, **{"out/x.png/keep": ""}),
             render(("--out", "out/x.png")) + ["--dump-passes", "dumps"]),
        Case("scene-empty-name", 2, r"--scene: empty file name", {}, ["render", "--scene", "", "--out", "out/f.png"]),
        Case("scene-missing", 1, r"nothere\.json", {}, render(("--scene", "nothere.json"))),
        Case("dump-passes-new-dir", 1, r"scene\.json", broken, RENDER + ["--dump-passes", "newdir"]),
        Case("dump-passes-nested-new-dir", 1, r"scene\.json", broken, RENDER + ["--dump-passes", "a/b/c"]),
        Case("dump-passes-file", 1, r"afile: --dump-passes is not a folder", dict(ok, afile="x"),
             RENDER + ["--dump-passes", "afile"]),
        Case("dump-passes-under-file", 1, r"afile/sub: --dump-passes folder cannot be made", dict(ok, afile="x"),
             RENDER + ["--dump-passes", "afile/sub"]),
        Case("dump-passes-empty", 2, r"--dump-passes: empty file name", ok, RENDER + ["--dump-passes", ""]),
        Case("bench-sweeps-unknown", 2, r"--sweeps: unknown sweep 'skin'", ok,
             ["bench", "--scene", "scene.json", "--frames", "1", "--sweeps", "msaa,skin"]),
        Case("bench-json-extension", 2, r"--json", ok,
             ["bench", "--scene", "scene.json", "--frames", "1", "--json", "out/r.txt"]),
        Case("screenshot-extension", 2, r"--screenshot", ok, ["demo", "--scene", "scene.json", "--screenshot", "s.bmp"]),
    ]
