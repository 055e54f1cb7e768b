"""Shared fixtures: shipped scene paths and a library built from them."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from skilltransfer.library import (
    REFERENCE_SCENE,
    REFERENCE_TASK,
    TRANSFER_SCENE,
    LadybugStore,
    load_task_file,
    open_library,
    scene_from_mjcf,
    shipped_scene,
    shipped_task,
)


@pytest.fixture(scope="session")
def drawer_xml() -> Path:
    return shipped_scene(REFERENCE_SCENE)


@pytest.fixture(scope="session")
def door_xml() -> Path:
    return shipped_scene(TRANSFER_SCENE)


@pytest.fixture(scope="session")
def task_file() -> Path:
    return shipped_task(REFERENCE_TASK)


@pytest.fixture
def library(
    tmp_path: Path, drawer_xml: Path, door_xml: Path, task_file: Path
) -> Iterator[LadybugStore]:
    """A library with both shipped scenes and the reference task."""
    with open_library(tmp_path / "lib") as lib:
        lib.put_scene(scene_from_mjcf(drawer_xml))
        lib.put_scene(scene_from_mjcf(door_xml))
        lib.put_task(load_task_file(task_file))
        yield lib
