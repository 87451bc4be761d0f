# The bench prints a row per pass and writes the JSON it promises (the --msaa and --skin-method
# sweeps among its variants), and --sweeps picks the sweeps it runs; --dump-passes writes every single-sampled image each pass wrote, named
# NN-<pass>-<image>.exr in execution order (a multisampled target through its resolve).
. "$(dirname "$0")/lib.bash"
"$MEDUSA" bench --validation --width 160 --height 90 --frames 2 --warmup 0 --json "$WORK/bench.json" > "$WORK/bench.txt" \
    || fail "bench exited $?"
grep -q "forward" "$WORK/bench.txt" || fail "bench table lacks the forward pass"
python3 - "$WORK/bench.json" <<'PY' || fail "bench JSON is malformed"
import json, sys
b = json.load(open(sys.argv[1]))
for key in ("device", "width", "height", "frames", "passes", "frame_ms_median"):
    assert key in b, key
assert b["width"] == 160 and b["frames"] == 2
names = [p["name"] for p in b["passes"]]
assert "shadow-copy" in names and "forward" in names and "msaa-resolve" in names and "tonemap" in names, names
msaa = [s for s in b["sweeps"] if s["option"] == "msaa"]
assert len(msaa) == 1 and [v["value"] for v in msaa[0]["variants"]] == ["1", "4"], msaa
# Both skin methods, each with its own skin passes measured and reported.
method = [s for s in b["sweeps"] if s["option"] == "skin-method"]
assert len(method) == 1 and [v["value"] for v in method[0]["variants"]] == ["texture", "screen"], method
for v in method[0]["variants"]:
    assert v["gpu_ms"] > 0 and v["reports"]["skin"]["skin method"] == v["value"], v
assert any(g["id"] == "frame.msaa-resolve" for g in b["groups"]), b["groups"]
for p in b["passes"]:
    assert p["gpu_ms_median"] >= 0 and p["gpu_ms_p95"] >= p["gpu_ms_median"] - 1e-9, p
# The copy reference: one entry per target the passes draw into, and every such pass a ratio to
# its own (the forward pass into the 4-sample HDR target, the tone map into the 8-bit output).
copies = {c["target"]: c for c in b["copy_reference"]}
assert all(c["gpu_ms_median"] > 0 for c in copies.values()), copies
for p in b["passes"]:
    if p["target"] == "-":
        assert "copies" not in p, p
        continue
    assert p["target"] in copies, (p, list(copies))
    assert abs(p["copies"] - p["gpu_ms_median"] / copies[p["target"]]["gpu_ms_median"]) < 1e-6, p
by_name = {p["name"]: p for p in b["passes"]}
assert by_name["forward"]["target"] == "160x90 RGBA16F x4", by_name["forward"]
assert by_name["tonemap"]["target"] == "160x90 RGBA8-sRGB", by_name["tonemap"]
assert by_name["msaa-resolve"]["target"] == "-", by_name["msaa-resolve"]
PY
"$MEDUSA" bench --width 96 --height 54 --frames 1 --warmup 0 --sweeps skin-method --json "$WORK/one.json" > /dev/null \
    || fail "bench --sweeps skin-method exited $?"
python3 -c 'import json, sys; s = json.load(open(sys.argv[1]))["sweeps"]; assert [x["option"] for x in s] == ["skin-method"], s' \
    "$WORK/one.json" || fail "bench --sweeps skin-method ran other sweeps"
"$MEDUSA" render --validation --width 96 --height 54 --out "$WORK/f.png" --dump-passes "$WORK/dump" || fail "dump exited $?"
# The key light's map: its still casters drawn into the kept map, copied into the frame's.
ls "$WORK/dump" | grep -qE '^[0-9]{2}-shadow-still-shadow-map_still\.exr$' || fail "no kept shadow map dump: $(ls "$WORK/dump")"
ls "$WORK/dump" | grep -qE '^[0-9]{2}-shadow-copy-shadow-map\.exr$' || fail "no shadow map dump: $(ls "$WORK/dump")"
ls "$WORK/dump" | grep -qE '^[0-9]{2}-msaa-resolve-hdr\.exr$' || fail "no resolved hdr dump: $(ls "$WORK/dump")"
! ls "$WORK/dump" | grep -q 'msaa\.exr$' || fail "a multisampled image was dumped"
"$MEDUSA" render --msaa 1 --width 96 --height 54 --out "$WORK/g.png" --dump-passes "$WORK/dump1" || fail "dump exited $?"
ls "$WORK/dump1" | grep -qE '^[0-9]{2}-forward-hdr\.exr$' || fail "no forward hdr dump at --msaa 1: $(ls "$WORK/dump1")"
ls "$WORK/dump" | grep -qE '^[0-9]{2}-tonemap-output\.exr$' || fail "no tonemap output dump"
finish
