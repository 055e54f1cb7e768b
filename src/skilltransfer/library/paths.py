"""Where the shipped scenes, tasks and vocabulary live inside the installed package."""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def data_dir() -> Path:
    return Path(str(resources.files("skilltransfer.library").joinpath("data")))


def scenes_dir() -> Path:
    return data_dir() / "scenes"


def tasks_dir() -> Path:
    return data_dir() / "tasks"


def shipped_scene(name: str) -> Path:
    """Path of a shipped scene by stem, e.g. ``drawer_cabinet``."""
    return scenes_dir() / f"{name}.xml"


def shipped_task(name: str) -> Path:
    return tasks_dir() / f"{name}.yaml"


REFERENCE_SCENE = "drawer_cabinet"
TRANSFER_SCENE = "door_cabinet"
REFERENCE_TASK = "drawer_stack_cups"
