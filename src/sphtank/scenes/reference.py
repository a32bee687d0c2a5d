"""The scene keys as a Markdown reference, generated from the scene schema (schema.yaml).

One table row per key of the schema: the dotted key (an array of objects as ``bodies[]``),
its type, its unit (read from the description, where it names one), its default, its
valid range (minimum, maximum, enum, number of items) and its description.

    python -m sphtank.scenes.reference > docs/scene-keys.md

regenerates the documentation page; tests/unit/test_docs.py fails while the page and the
schema disagree.
"""
from __future__ import annotations

import json
import re

from sphtank.scenes.load import schema

COMMAND = "python -m sphtank.scenes.reference > docs/scene-keys.md"

# Units as the descriptions write them, longest first so that "m/s2" is not read as "m".
_UNITS = ("kg m2/m", "N s/m", "kg/m3", "kg/m", "m/s2", "m/s", "1/s", "N/m", "rad", "degrees",
          "periods", "Pa", "N", "m", "s")
# A unit stands at the start of the description, after ", " or "in ", and ends the phrase:
# "inner length of the tank, m", "g, m/s2 (acts along -y)", "s of damped settling ...",
# "kt, N/m per m width", "smoothstep ramp length in periods (8.6)".
_UNIT_RE = re.compile(r"(?:^|, |\bin )(" + "|".join(re.escape(u) for u in _UNITS) + r")"
                      r"( per m width)?(?=$|[,;:]| \(| of )")


def unit(description: str) -> str:
    """The unit a key's description names ('' if none): the first unit that ends a phrase."""
    found = _UNIT_RE.search(description or "")
    if not found:
        return ""
    return found.group(1) + (found.group(2) or "")


def _type(node: dict) -> str:
    if "oneOf" in node:
        return " or ".join(_type(n) for n in node["oneOf"])
    if "enum" in node and "type" not in node:
        values = node["enum"]
        return "string" if all(isinstance(v, str) for v in values) else "enum"
    kind = node.get("type", "")
    if kind == "array":
        items = node.get("items", {})
        inner = _type(items) if items else ""
        return f"array of {inner}" if inner else "array"
    return str(kind)


def _numeric(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _value(value) -> str:
    """A default or bound as a scene file would write it."""
    if isinstance(value, str):
        return value if value else '""'
    if isinstance(value, bool) or value is None or isinstance(value, (list, dict)):
        return json.dumps(value)
    return repr(value)


def _bounds(node: dict) -> list[str]:
    parts = []
    if "exclusiveMinimum" in node:
        parts.append(f"> {_value(node['exclusiveMinimum'])}")
    if "minimum" in node:
        parts.append(f">= {_value(node['minimum'])}")
    if "exclusiveMaximum" in node:
        parts.append(f"< {_value(node['exclusiveMaximum'])}")
    if "maximum" in node:
        parts.append(f"<= {_value(node['maximum'])}")
    if "enum" in node:
        parts.append("one of " + ", ".join(f"`{_value(v)}`" for v in node["enum"]))
    if "pattern" in node:
        parts.append(f"matches `{node['pattern']}`")
    return parts


def valid_range(node: dict) -> str:
    """What the schema accepts beyond the type: bounds, choices, item counts, uniqueness."""
    if "oneOf" in node:
        return "; or ".join(r for r in (valid_range(n) for n in node["oneOf"]) if r)
    parts = _bounds(node)
    if node.get("type") == "array":
        lo, hi = node.get("minItems"), node.get("maxItems")
        if lo is not None and lo == hi:
            parts.append(f"{lo} items")
        elif lo is not None or hi is not None:
            parts.append(" and ".join(p for p in (f">= {lo} items" if lo is not None else "",
                                                  f"<= {hi} items" if hi is not None else "") if p))
        items = node.get("items", {})
        if items.get("type") != "object":
            inner = _bounds(items)
            if inner:
                parts.append("each " + ", ".join(inner))
            if items.get("type") == "array":
                n = items.get("minItems")
                if n is not None and n == items.get("maxItems"):
                    parts.append(f"each {n} numbers")
        if node.get("uniqueItems"):
            parts.append("no repeats")
    return "; ".join(parts)


def _cell(text: str) -> str:
    """Text fit for one cell of a Markdown table."""
    return " ".join(str(text).split()).replace("|", "\\|")


def _default(node: dict, required: bool) -> str:
    if "default" in node:
        return f"`{_value(node['default'])}`"
    return "required" if required else ""


def rows(node: dict | None = None, prefix: str = "", required: bool = False) -> list[tuple[str, ...]]:
    """(key, type, unit, default, valid range, description) for every key under node, in the
    schema's order; the root's own row is left out."""
    node = schema() if node is None else node
    out = []
    if prefix:
        kind = _type(node)
        numeric = any(k in kind for k in ("number", "integer"))
        description = node.get("description", "")
        out.append((prefix, kind, unit(description) if numeric else "", _default(node, required),
                    valid_range(node), description))
    if node.get("type") == "object" or "properties" in node:
        needed = set(node.get("required", ()))
        for name, child in node.get("properties", {}).items():
            out.extend(rows(child, f"{prefix}.{name}" if prefix else name, name in needed))
    elif node.get("type") == "array" and node.get("items", {}).get("type") == "object":
        items = node["items"]
        needed = set(items.get("required", ()))
        for name, child in items.get("properties", {}).items():
            out.extend(rows(child, f"{prefix}[].{name}", name in needed))
    return out


def markdown() -> str:
    """The reference page: an introduction and one table row per scene key."""
    head = [
        "# Scene keys",
        "",
        "Every key a scene file (`config/cases/*.yaml`) may hold, generated from the scene schema",
        "`src/sphtank/scenes/schema.yaml` (also `workflow/schemas/scene.schema.yaml`). Do not edit",
        "this page; regenerate it with",
        "",
        "```bash",
        COMMAND,
        "```",
        "",
        "A key is written with dots for nesting; `bodies[].mass` is the `mass` of each entry of",
        "the list `bodies`. *Default* is the value filled in when the key is absent (*required*:",
        "the scene must give it; blank: absent means the feature is off or the value is derived,",
        "as the description says). *Valid* is what the schema accepts beyond the type; a scene",
        "outside it is refused before anything runs, naming the key. Units are SI as the",
        "descriptions state them; forces, masses and stiffnesses are per metre of width (2D).",
        "See [Scenes](scenes.md) for how the sections fit together.",
        "",
        "| key | type | unit | default | valid | description |",
        "|---|---|---|---|---|---|",
    ]
    body = []
    for key, kind, u, default, valid, description in rows():
        body.append("| " + " | ".join(_cell(c) for c in (f"`{key}`", kind, u, default, valid, description)) + " |")
    return "\n".join(head + body) + "\n"


if __name__ == "__main__":
    import sys

    sys.stdout.write(markdown())
