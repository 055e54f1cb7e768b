"""YAML reading for the library's data files."""

from __future__ import annotations

import re
from typing import Any

import yaml


class _Yaml12BoolLoader(yaml.SafeLoader):
    """YAML loader where only true/false are booleans (YAML 1.1 also reads on/off/yes/no)."""


_Yaml12BoolLoader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Yaml12BoolLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


def load_yaml(text: str) -> Any:
    """Parse YAML so that relation names such as ``on`` stay strings."""
    return yaml.load(text, Loader=_Yaml12BoolLoader)
