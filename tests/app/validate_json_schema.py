#!/usr/bin/env python3
"""Validates a JSON document against a JSON Schema (draft 2020-12), for the tests.

usage: validate_json_schema.py SCHEMA DOCUMENT
exit 0: valid; 1: the document does not match (the reason on stderr); 2: bad schema or input.
Needs python3-jsonschema (scripts/bootstrap.sh).
"""
import json
import sys

try:
    import jsonschema
except ImportError as missing:  # not "does not match": a missing validator must not pass a test
    print(f"validate_json_schema: {missing} (install python3-jsonschema)", file=sys.stderr)
    sys.exit(2)


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        with open(sys.argv[1], encoding="utf-8") as f:
            schema = json.load(f)
        with open(sys.argv[2], encoding="utf-8") as f:
            document = json.load(f)
        jsonschema.Draft202012Validator.check_schema(schema)
    except (OSError, ValueError, jsonschema.SchemaError) as e:
        print(f"validate_json_schema: {e}", file=sys.stderr)
        return 2
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(document),
                    key=lambda e: list(e.path))
    for e in errors:
        path = "/".join(str(p) for p in e.path)
        print(f"{sys.argv[2]}: /{path}: {e.message}", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
