"""Every key of config/schema.yaml is documented in config/README.md."""

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def _keys(node, path, defs):
    """Dotted paths of the leaf keys below a schema node; keys of a scene are
    `<scene>.key`, of a named box `<section>.cells.<label>.<lattice>`."""
    ref = node.get("$ref", "").split("/")[-1]
    if ref == "scene":
        path = "<scene>"
    if ref:
        node = {**defs[ref], **{k: v for k, v in node.items() if k != "$ref"}}
    for key, sub in node.get("properties", {}).items():
        p = f"{path}.{key}" if path else key
        children = list(_keys(sub, p, defs))
        yield from children or [p]
    for sub in node.get("patternProperties", {}).values():
        yield from _keys(sub, "<scene>", defs)
    if isinstance(node.get("additionalProperties"), dict):
        names = node.get("propertyNames", {}).get("$ref", "").split("/")[-1]
        key = f"{path}.<{'lattice' if names == 'lattice' else 'label'}>"
        yield from list(_keys(node["additionalProperties"], key, defs)) or [key]


def test_every_schema_key_is_documented():
    schema = yaml.safe_load((ROOT / "config/schema.yaml").read_text())
    text = (ROOT / "config/README.md").read_text()
    keys = set(_keys(schema, "", schema["$defs"]))
    documented = {k for k in keys if f"`{k}`" in text}
    assert len(keys) > 60
    assert keys - documented == set()
