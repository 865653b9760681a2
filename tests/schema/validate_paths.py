#!/usr/bin/python3
"""Checks docs/path.schema.json against camanim's own reading of path files:
every path camanim accepts (paths/, fixtures) must validate, and files that break
the schema's rules (unknown field, both rotation and look_at, loop without period,
vfov out of range, unknown enum value) must not."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "docs/path.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

accepted = sorted(root.glob("paths/*.json")) + [root / "tests/cli/data/example.json"]
failures = 0
for file in accepted:
    errors = list(validator.iter_errors(json.loads(file.read_text())))
    if errors:
        failures += 1
        print(f"{file}: schema rejects a valid path: {errors[0].message}")

key = {"time": 0, "position": [0, 0, 0], "look_at": [0, 0, -1]}
rejected = {
    "unknown field": {"keyframes": [dict(key, positon=[1, 2, 3]), dict(key, time=1)]},
    "rotation and look_at": {"keyframes": [dict(key, rotation=[0, 0, 0, 1]), dict(key, time=1)]},
    "loop without period": {"ends": "loop", "keyframes": [key, dict(key, time=1)]},
    "vfov 180": {"keyframes": [dict(key, vfov=180), dict(key, time=1)]},
    "no keyframes": {"keyframes": []},
    "unknown track": {"track": "smooth", "keyframes": [key, dict(key, time=1)]},
    "up with rotation": {"keyframes": [{"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1], "up": [0, 1, 0]},
                                       dict(key, time=1)]},
}
# Every rotation_tangents name camanim reads, including the deprecated alias "seed".
tangent_names = ["secant", "log-average", "seed"]
for tangents in tangent_names:
    if not validator.is_valid({"rotation_tangents": tangents, "keyframes": [key, dict(key, time=1)]}):
        failures += 1
        print(f"schema rejects rotation_tangents {tangents!r}")
rejected["unknown rotation_tangents"] = {"rotation_tangents": "tcb", "keyframes": [key, dict(key, time=1)]}

for name, document in rejected.items():
    if validator.is_valid(document):
        failures += 1
        print(f"schema accepts an invalid path: {name}")

print(f"{len(accepted) + len(tangent_names) + len(rejected) - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
