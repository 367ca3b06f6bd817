#!/usr/bin/env python3
"""The golden study's trials field by field, so that a failing comparison names what moved.

  golden_fields.py fields TRIALS_JSONL       one line per trial and field: scalars as written,
                                             arrays and objects as the SHA-256 of their JSON
  golden_fields.py diff EXPECTED_TSV ACTUAL_TSV
                                             the first trial and field that differ; exit 1 if any
"""
import hashlib
import json
import sys


def fields(path):
    lines = []
    with open(path, encoding="utf-8") as trials:
        for text in trials:
            record = json.loads(text)
            key = f"{record['condition']}#{record['trial']}"
            for name, value in record.items():
                if isinstance(value, (list, dict)):
                    encoded = json.dumps(value, separators=(",", ":")).encode()
                    value = "sha256:" + hashlib.sha256(encoded).hexdigest()[:16]
                lines.append(f"{key}\t{name}\t{json.dumps(value)}")
    return lines


def diff(expected_path, actual_path):
    def read(path):
        with open(path, encoding="utf-8") as f:
            return [line.rstrip("\n").split("\t") for line in f if line.strip()]

    expected, actual = read(expected_path), read(actual_path)
    for want, got in zip(expected, actual):
        if want != got:
            if want[:2] == got[:2]:
                print(f"first difference: trial {want[0]}, field {want[1]}: "
                      f"expected {want[2]}, got {got[2]}")
            else:
                print(f"first difference: expected trial {want[0]} field {want[1]}, "
                      f"got trial {got[0]} field {got[1]}")
            return 1
    if len(expected) != len(actual):
        print(f"the trials' fields differ in number: expected {len(expected)}, got {len(actual)}")
        return 1
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "fields":
        print("\n".join(fields(sys.argv[2])))
    elif len(sys.argv) == 4 and sys.argv[1] == "diff":
        sys.exit(diff(sys.argv[2], sys.argv[3]))
    else:
        sys.exit(__doc__)
