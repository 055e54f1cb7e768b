"""The skill library: task graph, scene graph and state graph, stored as a Cypher graph.

Public API::

    from skilltransfer.library import open_library, scene_from_mjcf, load_task_file
    with open_library("lib") as lib:
        lib.put_scene(scene_from_mjcf("drawer_cabinet.xml"))
        lib.put_task(load_task_file("drawer_stack_cups.yaml"))
        lib.require("drawer_cabinet", "grasp", "gripper", "drawer_handle")

Frames: world origin at the table-top centre, +z up, metres; quaternions w-x-y-z.
"""

from skilltransfer.library.errors import (
    LibraryError,
    NotFoundError,
    SceneFileError,
    StateError,
    StoreError,
    TaskFileError,
    UnknownActionError,
    UnknownPartError,
)
from skilltransfer.library.mjcf import category_from_name, scene_from_mjcf
from skilltransfer.library.paths import (
    REFERENCE_SCENE,
    REFERENCE_TASK,
    TRANSFER_SCENE,
    shipped_scene,
    shipped_task,
)
from skilltransfer.library.require import JointInfo, RequireResult
from skilltransfer.library.scene import (
    GRIPPER,
    AttachRelation,
    JointRelation,
    Part,
    SceneGraph,
    SpatialRelation,
)
from skilltransfer.library.state import Measurement, Pose, apply_obtain, holds, unmet
from skilltransfer.library.store import LadybugStore, LibraryStore, open_library
from skilltransfer.library.task import Subtask, Task, check_task, load_task_file
from skilltransfer.library.triples import relation_triples
from skilltransfer.library.vocabulary import Vocabulary, default_vocabulary

__all__ = [
    "GRIPPER",
    "REFERENCE_SCENE",
    "REFERENCE_TASK",
    "TRANSFER_SCENE",
    "AttachRelation",
    "JointInfo",
    "JointRelation",
    "LadybugStore",
    "LibraryError",
    "LibraryStore",
    "Measurement",
    "NotFoundError",
    "Part",
    "Pose",
    "RequireResult",
    "SceneFileError",
    "SceneGraph",
    "SpatialRelation",
    "StateError",
    "StoreError",
    "Subtask",
    "Task",
    "TaskFileError",
    "UnknownActionError",
    "UnknownPartError",
    "Vocabulary",
    "apply_obtain",
    "category_from_name",
    "check_task",
    "default_vocabulary",
    "holds",
    "load_task_file",
    "open_library",
    "relation_triples",
    "scene_from_mjcf",
    "shipped_scene",
    "shipped_task",
    "unmet",
]
