#!/usr/bin/env python3
"""Runs the bad-input corpus (tests/corpus/cases_*.py) against a medusa binary.
Usage: run_corpus.py MEDUSA [NAME_REGEX]. Exit 0 when every case behaves, 1 otherwise."""
import concurrent.futures
import importlib
import os
import pathlib
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import corpus  # noqa: E402

FAMILIES = ["cases_scene", "cases_assets", "cases_options"]


def all_cases():
    cases = []
    for family in FAMILIES:
        cases += importlib.import_module(family).cases()
    corpus.check_unique(cases)
    return cases


def child_env():
    """The environment medusa runs in: ours, plus LD_PRELOAD from MEDUSA_PRELOAD (the sanitizer
    run preloads libraries into medusa alone; see tests/sanitizers/run.sh)."""
    env = dict(os.environ)
    if env.get("MEDUSA_PRELOAD"):
        env["LD_PRELOAD"] = env["MEDUSA_PRELOAD"]
    return env


def snapshot(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def run_case(medusa, root, case):
    folder = root / case.name
    (folder / "out").mkdir(parents=True)
    for name, content in case.files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    before = snapshot(folder)
    try:
        done = subprocess.run([medusa] + case.args, cwd=folder, capture_output=True, timeout=120, env=child_env())
        output = (done.stdout + done.stderr).decode(errors="replace")
        code = done.returncode
    except subprocess.TimeoutExpired:
        return [f"{case.name}: timed out after 120 s"]
    problems = []
    shown = output if len(output) < 600 else output[:600] + f"... ({len(output)} characters)"
    if code != case.code:
        problems.append(f"exit {code}, expected {case.code}")
    if not re.search(case.message, output):
        problems.append(f"output lacks /{case.message}/")
    if len(output) > case.max_output:
        problems.append(f"output is {len(output)} characters long")
    after = snapshot(folder)
    if after != before:
        problems.append("left behind: " + ", ".join(sorted(set(after) - set(before))) +
                        ("; removed: " + ", ".join(sorted(set(before) - set(after))) if set(before) - set(after) else ""))
    return [f"{case.name}: {p}\n    output: {shown.strip()}" for p in problems]


def main():
    medusa = os.path.abspath(sys.argv[1])
    pattern = re.compile(sys.argv[2]) if len(sys.argv) > 2 else None
    cases = [c for c in all_cases() if not pattern or pattern.search(c.name)]
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda c: run_case(medusa, root, c), cases))
    failed = [r for r in results if r]
    for problems in failed:
        for p in problems:
            print("FAIL", p)
    print(f"{len(cases) - len(failed)} of {len(cases)} bad inputs handled")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
