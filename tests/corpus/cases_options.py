"""Bad command lines."""
from corpus import RENDER, Case, scene, sphere


def cases():
    ok_scene = scene([sphere()])
    return [
        Case("scene-empty-name", 1, r"--scene.*(empty|no file)", {}, ["render", "--scene", "", "--out", "out/f.png"]),
        Case("dump-passes-new-dir", 1, r"scene\.json", {"scene.json": "{"},
             RENDER + ["--dump-passes", "newdir"]),
    ]
