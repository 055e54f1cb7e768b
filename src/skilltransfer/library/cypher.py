"""The library as Cypher code: a script of CREATE statements that rebuilds it.

The script keeps to a portable subset that loads into the embedded database and into Neo4j: one
label per node, a string key ``name``, backticks around every label, type and property, scalar or
flat float-list properties, floats always written with a decimal point, one statement per line.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from skilltransfer.library.errors import StoreError
from skilltransfer.library.records import Rows


def literal(value: Any) -> str:
    """A Cypher literal of a property value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise StoreError(f"cannot write the non-finite number {value} as Cypher")
        return np.format_float_positional(value, trim="0")
    if isinstance(value, str):
        return "'" + value.replace("\\", "\\\\").replace("'", "\\'").replace("\n", "\\n") + "'"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(literal(float(v)) for v in value) + "]"
    raise StoreError(f"cannot write {type(value).__name__} as a Cypher property")


def properties(props: dict[str, Any]) -> str:
    return "{" + ", ".join(f"`{k}`: {literal(v)}" for k, v in props.items()) + "}"


def script(rows: Rows) -> str:
    """CREATE statements, nodes first, one per line, each ending with ``;``."""
    lines = [f"CREATE (:`{label}` {properties(props)});" for label, props in rows.nodes]
    for rtype, sl, sk, dl, dk, props in rows.edges:
        body = f" {properties(props)}" if props else ""
        lines.append(
            f"MATCH (a:`{sl}` {{`name`: {literal(sk)}}}), (b:`{dl}` {{`name`: {literal(dk)}}}) "
            f"CREATE (a)-[:`{rtype}`{body}]->(b);"
        )
    return "\n".join(lines) + "\n"


def statements(text: str, where: str = "cypher script") -> list[str]:
    """Split a script written by :func:`script` (one statement per line) into statements."""
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("//"):
            continue
        if not line.endswith(";"):
            raise StoreError(f"{where}: line {n}: a statement must end with ';'")
        out.append(line[:-1])
    return out
