"""Storage of the skill library behind a small interface, with the embedded ``ladybug`` database.

:class:`LibraryStore` lists what the other layers need; :class:`LadybugStore` implements it on an
on-disk ladybug database in a directory (``DIR/library.lbdb``). Every write runs in one
transaction: when it fails, the library is left exactly as it was.
"""

from __future__ import annotations

import contextlib
import os
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any, Protocol

from skilltransfer.library import cypher
from skilltransfer.library.errors import LibraryError, NotFoundError, StoreError
from skilltransfer.library.records import (
    NODE_TABLES,
    REL_TABLES,
    SCENE_REL_TYPES,
    Rows,
    fact_rows,
    part_from_props,
    part_key,
    part_props,
    relation_from_props,
    relation_rows,
    scene_rows,
    subtask_from_props,
    task_rows,
)
from skilltransfer.library.require import RequireResult, build_require
from skilltransfer.library.scene import SceneGraph
from skilltransfer.library.state import Measurement, Triple, apply_obtain
from skilltransfer.library.task import Task, check_task

DB_FILE = "library.lbdb"


class LibraryStore(Protocol):
    """What the layers ask of a skill-library store."""

    def scene_names(self) -> list[str]: ...
    def task_names(self) -> list[str]: ...
    def put_scene(self, graph: SceneGraph, replace: bool = False) -> None: ...
    def get_scene(self, name: str) -> SceneGraph: ...
    def update_scene(self, graph: SceneGraph) -> None: ...
    def put_task(self, task: Task, replace: bool = False) -> Task: ...
    def get_task(self, name: str) -> Task: ...
    def require(self, scene: str, action: str, actor: str, target: str) -> RequireResult: ...
    def obtain(
        self,
        scene: str,
        states: list[Triple],
        measured: Measurement | None = None,
        at: list[float] | None = None,
    ) -> SceneGraph: ...
    def export_cypher(self) -> str: ...
    def import_cypher(self, text: str, where: str = "cypher script") -> None: ...
    def close(self) -> None: ...


def _quote(name: str) -> str:
    return f"`{name}`"


class LadybugStore:
    """A skill library in ``directory`` (created when ``create`` and it is missing or empty)."""

    def __init__(self, directory: str | Path, create: bool = True, read_only: bool = False):
        import ladybug

        self.directory = Path(directory)
        path = self.directory / DB_FILE
        if self.directory.exists() and not self.directory.is_dir():
            raise StoreError(f"{self.directory}: is a file, not a library directory")
        exists = path.exists()
        if not exists:
            if self.directory.is_dir() and any(self.directory.iterdir()):
                raise StoreError(
                    f"{self.directory}: not a skill library (no {DB_FILE}); "
                    "use an empty or new directory"
                )
            if not create or read_only:
                raise StoreError(f"{self.directory}: no skill library here")
            self.directory.mkdir(parents=True, exist_ok=True)
        try:
            self._db = ladybug.Database(str(path), read_only=read_only)
            self._conn = ladybug.Connection(self._db)
        except RuntimeError as exc:
            msg = str(exc)
            if "lock" in msg.lower():
                pid = re.search(r"PID (\d+)", msg)
                who = f" (process {pid.group(1)})" if pid else ""
                raise StoreError(
                    f"{self.directory}: the library is open for writing in another process{who}"
                ) from None
            raise StoreError(f"{self.directory}: cannot open the library: {msg}") from None
        if exists:
            self._check_schema()
        elif not read_only:
            self._create_schema()

    # ---- plumbing ---------------------------------------------------------------------------
    def _run(self, query: str, params: dict[str, Any] | None = None) -> list[list[Any]]:
        try:
            result = self._conn.execute(query, params or {})
        except RuntimeError as exc:
            raise StoreError(f"{self.directory}: {str(exc).splitlines()[0]}") from None
        return result.get_all() if result.has_next() else []

    @contextlib.contextmanager
    def transaction(self) -> Iterator[None]:
        """All statements inside commit together or not at all."""
        self._conn.execute("BEGIN TRANSACTION")
        try:
            yield
        except BaseException:
            with contextlib.suppress(RuntimeError):  # a failed statement already rolled back
                self._conn.execute("ROLLBACK")
            raise
        self._conn.execute("COMMIT")

    def _create_schema(self) -> None:
        for label, cols in NODE_TABLES.items():
            spec = ", ".join(f"{_quote(k)} {t}" for k, t in cols.items())
            self._run(
                f"CREATE NODE TABLE IF NOT EXISTS {_quote(label)}"
                f"({spec}, PRIMARY KEY({_quote('name')}))"
            )
        for rtype, (pairs, cols) in REL_TABLES.items():
            ends = ", ".join(f"FROM {_quote(a)} TO {_quote(b)}" for a, b in pairs)
            extra = "".join(f", {_quote(k)} {t}" for k, t in cols.items())
            self._run(f"CREATE REL TABLE IF NOT EXISTS {_quote(rtype)}({ends}{extra})")

    def _check_schema(self) -> None:
        tables = {row[1] for row in self._run("CALL show_tables() RETURN *")}
        missing = (set(NODE_TABLES) | set(REL_TABLES)) - tables
        if missing:
            raise StoreError(
                f"{self.directory}: not a skill library (missing tables: "
                f"{', '.join(sorted(missing))})"
            )

    def _write(self, rows: Rows) -> None:
        by_label: dict[str, list[dict[str, Any]]] = {}
        for label, props in rows.nodes:
            by_label.setdefault(label, []).append(props)
        for label, items in by_label.items():
            cols = ", ".join(f"{_quote(k)}: r.{_quote(k)}" for k in items[0])
            self._run(f"UNWIND $rows AS r CREATE (:{_quote(label)} {{{cols}}})", {"rows": items})
        by_type: dict[tuple[str, str, str], list[dict[str, Any]]] = {}
        for rtype, sl, sk, dl, dk, props in rows.edges:
            by_type.setdefault((rtype, sl, dl), []).append({"src": sk, "dst": dk, "p": props})
        for (rtype, sl, dl), items in by_type.items():
            keys = list(items[0]["p"])
            cols = ", ".join(f"{_quote(k)}: r.{_quote(k)}" for k in keys)
            flat = [{"src": i["src"], "dst": i["dst"], **i["p"]} for i in items]
            self._run(
                f"UNWIND $rows AS r MATCH (a:{_quote(sl)} {{`name`: r.src}}), "
                f"(b:{_quote(dl)} {{`name`: r.dst}}) "
                f"CREATE (a)-[:{_quote(rtype)}{' {' + cols + '}' if keys else ''}]->(b)",
                {"rows": flat},
            )

    # ---- scenes -----------------------------------------------------------------------------
    def scene_names(self) -> list[str]:
        return sorted(r[0] for r in self._run("MATCH (s:`Scene`) RETURN s.`name`"))

    def task_names(self) -> list[str]:
        return sorted(r[0] for r in self._run("MATCH (t:`Task`) RETURN t.`name`"))

    def put_scene(self, graph: SceneGraph, replace: bool = False) -> None:
        """Store a new scene (or replace one of the same name when ``replace``)."""
        exists = graph.name in self.scene_names()
        if exists and not replace:
            raise StoreError(
                f"{self.directory}: scene {graph.name!r} is already in the library "
                "(use --replace, or --name to store it under another name)"
            )
        if exists and self._tasks_of(graph.name):
            raise StoreError(
                f"{self.directory}: scene {graph.name!r} is used by task(s) "
                f"{', '.join(self._tasks_of(graph.name))}; it cannot be replaced"
            )
        with self.transaction():
            if exists:
                self._delete_scene(graph.name)
            self._write(scene_rows(graph))

    def _tasks_of(self, scene: str) -> list[str]:
        return sorted(
            r[0]
            for r in self._run(
                "MATCH (t:`Task`) WHERE t.`scene` = $s RETURN t.`name`", {"s": scene}
            )
        )

    def _delete_scene(self, name: str) -> None:
        self._run("MATCH (p:`Part`) WHERE p.`scene` = $s DETACH DELETE p", {"s": name})
        self._run("MATCH (f:`Fact`) WHERE f.`scene` = $s DETACH DELETE f", {"s": name})
        self._run("MATCH (s:`Scene` {`name`: $s}) DETACH DELETE s", {"s": name})

    def get_scene(self, name: str) -> SceneGraph:
        found = self._run("MATCH (s:`Scene` {`name`: $s}) RETURN s.`source`", {"s": name})
        if not found:
            raise NotFoundError(
                f"{self.directory}: no scene {name!r} in the library "
                f"(scenes: {', '.join(self.scene_names()) or 'none'})"
            )
        parts = [
            part_from_props(r[0])
            for r in self._run(
                "MATCH (:`Scene` {`name`: $s})-[:`HAS_PART`]->(p:`Part`) RETURN p "
                "ORDER BY p.`name`",
                {"s": name},
            )
        ]
        rels = []
        for rtype, parent, child, props in self._run(
            "MATCH (a:`Part`)-[r]->(b:`Part`) WHERE a.`scene` = $s "
            "RETURN label(r), a.`body`, b.`body`, r",
            {"s": name},
        ):
            rels.append(relation_from_props(rtype, parent, child, props))
        facts = {
            f"{s}|{r}": v
            for s, r, v in self._run(
                "MATCH (f:`Fact`) WHERE f.`scene` = $s RETURN f.`subject`, f.`relation`, f.`value`",
                {"s": name},
            )
        }
        graph = SceneGraph(name=name, source=found[0][0], parts=parts, relations=rels, facts=facts)
        return graph.canonical()

    def update_scene(self, graph: SceneGraph) -> None:
        """Write back a changed scene state: part poses, relations and facts (tasks untouched)."""
        old = self.get_scene(graph.name)
        if {p.name for p in old.parts} != {p.name for p in graph.parts}:
            raise StoreError(f"scene {graph.name!r}: an update cannot add or remove parts")
        with self.transaction():
            rows = [part_props(graph.name, p) for p in graph.parts]
            cols = ", ".join(f"p.{_quote(k)} = r.{_quote(k)}" for k in rows[0] if k != "name")
            self._run(
                f"UNWIND $rows AS r MATCH (p:`Part` {{`name`: r.name}}) SET {cols}", {"rows": rows}
            )
            for rtype in SCENE_REL_TYPES:
                self._run(
                    f"MATCH (a:`Part`)-[r:{_quote(rtype)}]->(:`Part`) "
                    "WHERE a.`scene` = $s DELETE r",
                    {"s": graph.name},
                )
            self._run("MATCH (f:`Fact`) WHERE f.`scene` = $s DETACH DELETE f", {"s": graph.name})
            rows_out = relation_rows(graph)
            rows_out.extend(fact_rows(graph))
            self._write(rows_out)

    # ---- tasks ------------------------------------------------------------------------------
    def put_task(self, task: Task, replace: bool = False, where: str = "") -> Task:
        """Check a task against its stored scene and store it; returns the normalised task."""
        graph = self.get_scene(task.scene) if task.scene in self.scene_names() else None
        if graph is None:
            raise LibraryError(
                f"{where or 'task ' + repr(task.name)}: field scene: no scene {task.scene!r} in "
                f"the library (import it first; scenes: {', '.join(self.scene_names()) or 'none'})"
            )
        task = check_task(task, graph, where=where)
        exists = task.name in self.task_names()
        if exists and not replace:
            raise StoreError(f"{self.directory}: task {task.name!r} is already in the library")
        with self.transaction():
            if exists:
                self._delete_task(task.name)
            self._write(task_rows(task, {p.name for p in graph.parts}))
        return task

    def _delete_task(self, name: str) -> None:
        self._run(
            "MATCH (:`Subtask` {`task`: $t})-[:`CONTAIN`]->(p:`Primitive`) DETACH DELETE p",
            {"t": name},
        )
        self._run("MATCH (s:`Subtask`) WHERE s.`task` = $t DETACH DELETE s", {"t": name})
        self._run("MATCH (t:`Task` {`name`: $t}) DETACH DELETE t", {"t": name})
        self._run("MATCH (s:`State`) WHERE NOT (:`Subtask`)-[]->(s) DETACH DELETE s")

    def get_task(self, name: str) -> Task:
        found = self._run("MATCH (t:`Task` {`name`: $t}) RETURN t", {"t": name})
        if not found:
            raise NotFoundError(
                f"{self.directory}: no task {name!r} in the library "
                f"(tasks: {', '.join(self.task_names()) or 'none'})"
            )
        t = found[0][0]
        subtasks = []
        for (props,) in self._run(
            "MATCH (s:`Subtask`) WHERE s.`task` = $t RETURN s ORDER BY s.`order`", {"t": name}
        ):
            prims = [
                r[0]
                for r in self._run(
                    "MATCH (:`Subtask` {`name`: $k})-[:`CONTAIN`]->(p:`Primitive`) "
                    "RETURN p.`action` ORDER BY p.`order`",
                    {"k": props["name"]},
                )
            ]
            states = {}
            for kind in ("REQUIRE", "OBTAIN"):
                states[kind] = [
                    tuple(r)
                    for r in self._run(
                        f"MATCH (:`Subtask` {{`name`: $k}})-[e:{_quote(kind)}]->(s:`State`) "
                        "RETURN s.`subject`, s.`relation`, s.`value` ORDER BY e.`order`",
                        {"k": props["name"]},
                    )
                ]
            subtasks.append(subtask_from_props(props, prims, states["REQUIRE"], states["OBTAIN"]))
        task = Task(
            name=t["name"],
            description=t["description"],
            scene=t["scene"],
            target=t["target"],
            subtasks=subtasks,
        )
        return task

    # ---- state graph ------------------------------------------------------------------------
    def require(self, scene: str, action: str, actor: str, target: str) -> RequireResult:
        """What the motion layer needs to execute ``action`` by ``actor`` on ``target``."""
        rows = self._run("MATCH (p:`Part` {`name`: $k}) RETURN p", {"k": part_key(scene, target)})
        if not rows:
            self.get_scene(scene)  # raises when the scene itself is missing
            raise NotFoundError(f"scene {scene!r} has no part {target!r}")
        target_part = part_from_props(rows[0][0])
        joint, via, key = None, None, part_key(scene, target)
        for _ in range(64):  # walk up ATTACH edges to the first jointed body
            found = self._run(
                "MATCH (a:`Part`)-[j:`JOINT`]->(b:`Part` {`name`: $k}) "
                "RETURN a.`body`, b.`body`, j",
                {"k": key},
            )
            if found:
                parent, child, props = found[0]
                joint = relation_from_props("JOINT", parent, child, props)
                via = child if child != target else None
                break
            up = self._run(
                "MATCH (a:`Part`)-[:`ATTACH`]->(b:`Part` {`name`: $k}) RETURN a.`name`", {"k": key}
            )
            if not up:
                break
            key = up[0][0]
        facts = dict(
            self._run(
                "MATCH (f:`Fact`) WHERE f.`scene` = $s AND f.`subject` = $a "
                "RETURN f.`relation`, f.`value`",
                {"s": scene, "a": actor},
            )
        )
        actor_rows = self._run(
            "MATCH (p:`Part` {`name`: $k}) RETURN p", {"k": part_key(scene, actor)}
        )
        actor_part = part_from_props(actor_rows[0][0]) if actor_rows else None
        return build_require(
            scene, action, actor, target, target_part, joint, via, facts, actor_part
        )

    def obtain(
        self,
        scene: str,
        states: list[Triple],
        measured: Measurement | None = None,
        at: list[float] | None = None,
    ) -> SceneGraph:
        """Apply Obtain states (and measurements) to a stored scene; returns the new graph."""
        graph = apply_obtain(self.get_scene(scene), states, measured=measured, at=at)
        self.update_scene(graph)
        return graph

    # ---- export / import --------------------------------------------------------------------
    def rows(self) -> Rows:
        rows = Rows()
        graphs = {n: self.get_scene(n) for n in self.scene_names()}
        for g in graphs.values():
            rows.extend(scene_rows(g))
        for name in self.task_names():
            t = self.get_task(name)
            rows.extend(task_rows(t, {p.name for p in graphs[t.scene].parts}))
        return rows

    def export_cypher(self) -> str:
        return cypher.script(self.rows())

    def export_json(self) -> dict[str, Any]:
        return {
            "scenes": [self.get_scene(n).model_dump() for n in self.scene_names()],
            "tasks": [self.get_task(n).model_dump() for n in self.task_names()],
        }

    def import_cypher(self, text: str, where: str = "cypher script") -> None:
        """Run a Cypher script (as written by :meth:`export_cypher`) in one transaction."""
        stmts = cypher.statements(text, where)
        with self.transaction():
            for n, stmt in enumerate(stmts, 1):
                try:
                    self._run(stmt)
                except StoreError as exc:
                    raise StoreError(
                        f"{where}: statement {n}: {str(exc).splitlines()[0]}"
                    ) from None

    def close(self) -> None:
        self._conn.close()
        self._db.close()

    def __enter__(self) -> LadybugStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def open_library(
    directory: str | Path, create: bool = True, read_only: bool = False
) -> LadybugStore:
    """Open (or create) the skill library in ``directory``."""
    return LadybugStore(os.fspath(directory), create=create, read_only=read_only)
