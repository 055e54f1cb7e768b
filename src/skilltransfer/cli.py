"""The ``skilltransfer`` command line. Errors print one line and exit with code 2."""

from __future__ import annotations

import json
import sys
import tempfile
import time
from contextlib import nullcontext
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

from skilltransfer.errors import SkillTransferError
from skilltransfer.library import (
    REFERENCE_SCENE,
    REFERENCE_TASK,
    TRANSFER_SCENE,
    LadybugStore,
    load_task_file,
    open_library,
    relation_triples,
    scene_from_mjcf,
    shipped_scene,
    shipped_task,
)
from skilltransfer.library.errors import LibraryError
from skilltransfer.library.paths import scenes_dir, tasks_dir
from skilltransfer.library.state import Measurement

app = typer.Typer(add_completion=False, no_args_is_help=True, help=__doc__)
library_app = typer.Typer(no_args_is_help=True, help="Build, inspect and query the skill library.")
query_app = typer.Typer(no_args_is_help=True, help="Queries of the state graph.")
experiment_app = typer.Typer(no_args_is_help=True, help="The paper's experiments.")
app.add_typer(library_app, name="library")
tactile_app = typer.Typer(no_args_is_help=True, help="Tactile contour extraction.")
motion_app = typer.Typer(no_args_is_help=True, help="Motion planning on the scene's voxel map.")
app.add_typer(motion_app, name="motion")
baseline_app = typer.Typer(no_args_is_help=True, help="The SAC direct-transfer baseline.")
app.add_typer(baseline_app, name="baseline")
app.add_typer(experiment_app, name="experiment")
app.add_typer(tactile_app, name="tactile")
sim_app = typer.Typer(no_args_is_help=True, help="The simulated world (robosuite on MuJoCo).")
app.add_typer(sim_app, name="sim")
library_app.add_typer(query_app, name="query")
console = Console()

DbOption = Annotated[Path, typer.Option("--db", help="library directory (created if missing)")]
JsonFlag = Annotated[bool, typer.Option("--json", help="print JSON")]
DEMO_TASK = "Open the door, take the cups out and stack them."


def _print_json(obj: object) -> None:
    sys.stdout.write(json.dumps(obj, indent=2) + "\n")


# ---- library ----------------------------------------------------------------------------------
@library_app.command("import-scene")
def import_scene(
    file: Annotated[Path, typer.Argument(help="MJCF scene file")],
    db: DbOption,
    name: Annotated[str | None, typer.Option(help="scene name (default: file stem)")] = None,
    replace: Annotated[bool, typer.Option(help="replace a scene of the same name")] = False,
) -> None:
    """Parse an MJCF scene with MuJoCo and store its scene graph."""
    graph = scene_from_mjcf(file, name)
    with open_library(db) as lib:
        lib.put_scene(graph, replace=replace)
    console.print(
        f"imported scene [bold]{graph.name}[/]: {len(graph.parts)} parts, "
        f"{len(graph.relations)} relations"
    )


@library_app.command("add-task")
def add_task(
    file: Annotated[Path, typer.Argument(help="task file (YAML or JSON)")],
    db: DbOption,
    replace: Annotated[bool, typer.Option(help="replace a task of the same name")] = False,
) -> None:
    """Check a task file against its scene and store it in the task graph."""
    task = load_task_file(file)
    with open_library(db, create=False) as lib:
        task = lib.put_task(task, replace=replace, where=str(file))
    console.print(f"added task [bold]{task.name}[/]: {len(task.subtasks)} subtasks")


@library_app.command("import-cypher")
def import_cypher(
    file: Annotated[Path, typer.Argument(help="Cypher script from `library export`")],
    db: DbOption,
) -> None:
    """Load a Cypher export into a library (all statements or none)."""
    if not file.is_file():
        raise LibraryError(f"{file}: no such Cypher script")
    with open_library(db) as lib:
        lib.import_cypher(file.read_text(), where=str(file))
        console.print(f"loaded {file}: scenes {lib.scene_names()}, tasks {lib.task_names()}")


@library_app.command("show")
def show(db: DbOption) -> None:
    """Print the library: scenes with their parts and relations, tasks with their subtasks."""
    with open_library(db, create=False, read_only=True) as lib:
        print_library(lib)


@library_app.command("export")
def export(
    db: DbOption,
    format: Annotated[str, typer.Option("--format", help="json | cypher | triples")] = "json",
    out: Annotated[Path | None, typer.Option(help="write to a file instead of stdout")] = None,
) -> None:
    """Export the whole library as JSON, a Cypher script, or relation triples."""
    if format not in ("json", "cypher", "triples"):
        raise LibraryError(f"--format: expected json, cypher or triples, not {format!r}")
    with open_library(db, create=False, read_only=True) as lib:
        if format == "json":
            text = json.dumps(lib.export_json(), indent=2) + "\n"
        elif format == "cypher":
            text = lib.export_cypher()
        else:
            text = "".join(
                f"// scene {n}\n" + "\n".join(relation_triples(lib.get_scene(n))) + "\n"
                for n in lib.scene_names()
            )
    if out is None:
        sys.stdout.write(text)
    else:
        out.write_text(text)
        console.print(f"wrote {out}")


@library_app.command("path")
def path() -> None:
    """Print where the shipped scenes and tasks live."""
    typer.echo(f"scenes: {scenes_dir()}")
    typer.echo(f"tasks:  {tasks_dir()}")


def _scene_for(lib: LadybugStore, scene: str | None, part: str) -> str:
    if scene:
        return scene
    having = [n for n in lib.scene_names() if lib.get_scene(n).has_part(part)]
    if len(having) == 1:
        return having[0]
    if not having:
        raise LibraryError(f"--target: no scene in the library has a part {part!r}")
    raise LibraryError(
        f"--target: {part!r} is in scenes {', '.join(having)}; name one with --scene"
    )


@query_app.command("require")
def query_require(
    db: DbOption,
    action: Annotated[str, typer.Option(help="action (or alias) from the vocabulary")],
    actor: Annotated[str, typer.Option(help="actor object, e.g. gripper")],
    target: Annotated[str, typer.Option(help="target part")],
    scene: Annotated[
        str | None, typer.Option(help="scene (default: the one with the target)")
    ] = None,
    as_json: JsonFlag = False,
) -> None:
    """What executing (action, actor, target) needs: target pose and size, joint, actor state."""
    with open_library(db, create=False, read_only=True) as lib:
        result = lib.require(_scene_for(lib, scene, target), action, actor, target)
    if as_json:
        _print_json(result.model_dump())
    else:
        console.print_json(result.model_dump_json())


@library_app.command("obtain")
def obtain(
    db: DbOption,
    scene: Annotated[str, typer.Option(help="scene to update")],
    state: Annotated[list[str], typer.Option(help="'subject relation value', repeatable")],
    measured: Annotated[
        Path | None, typer.Option(help="JSON with joint_positions/part_poses")
    ] = None,
) -> None:
    """Apply Obtain states (and optional measurements) to a stored scene graph."""
    triples = []
    for s in state:
        items = s.split()
        if len(items) != 3:
            raise LibraryError(f"--state {s!r}: expected 'subject relation value'")
        triples.append(tuple(items))
    meas = None
    if measured is not None:
        try:
            meas = Measurement.model_validate_json(measured.read_text())
        except (OSError, ValueError) as exc:
            msg = str(exc).splitlines()[0]
            raise LibraryError(f"{measured}: not a measurement file: {msg}") from None
    with open_library(db, create=False) as lib:
        graph = lib.obtain(scene, triples, measured=meas)
    console.print(f"updated scene [bold]{scene}[/]: {len(graph.relations)} relations")


# ---- output -----------------------------------------------------------------------------------
def print_library(lib: LadybugStore) -> None:
    for name in lib.scene_names():
        g = lib.get_scene(name)
        table = Table(title=f"scene {name} ({g.source})", title_justify="left")
        for col in ("part", "category", "object", "position m", "half extents m", "movable"):
            table.add_column(col)
        for p in g.parts:
            table.add_row(
                p.name,
                p.category,
                p.object,
                _v(p.position),
                _v(p.half_extents),
                "yes" if p.movable else "",
            )
        console.print(table)
        rel = Table(title=f"relations of {name}", title_justify="left")
        for col in ("type", "parent", "child", "details"):
            rel.add_column(col)
        for r in g.relations:
            detail = ""
            if r.type == "joint":
                detail = f"{r.joint_type} axis {_v(r.axis)} range {_v(r.range)} q={r.position:.3f}"
            rel.add_row(r.type, r.parent, r.child, detail)
        console.print(rel)
        console.print("facts: " + ", ".join(f"{k} = {v}" for k, v in g.facts.items()))
    for name in lib.task_names():
        t = lib.get_task(name)
        console.print(_subtask_table(f"task {name}: {t.description}", t.subtasks))


def _subtask_table(title: str, subtasks: list) -> Table:
    table = Table(title=title, title_justify="left")
    for col in ("#", "action", "actor", "target", "require", "obtain"):
        table.add_column(col)
    for i, st in enumerate(subtasks):
        table.add_row(
            str(i), st.action, st.actor, st.target, _states(st.require), _states(st.obtain)
        )
    return table


def _v(v: list[float]) -> str:
    return "[" + ", ".join(f"{x:.3f}" for x in v) + "]"


def _states(states: list[tuple[str, str, str]]) -> str:
    return "\n".join(f"({a}, {b}, {c})" for a, b, c in states)


# ---- task-level transfer ----------------------------------------------------------------------
@app.command("plan")
def plan(
    db: DbOption,
    reference: Annotated[str, typer.Option(help="name of the known task in the library")],
    scene: Annotated[Path, typer.Option(help="MJCF of the new scene (imported if needed)")],
    task: Annotated[str, typer.Option(help="the new task, in words")],
    planner: Annotated[str, typer.Option(help="offline | llm")] = "offline",
    model: Annotated[str, typer.Option(help="chat model for --planner llm")] = "gpt-4o",
    base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible endpoint")] = None,
    max_retries: Annotated[int, typer.Option(help="re-asks after an invalid reply")] = 2,
    cache_dir: Annotated[
        Path | None, typer.Option(help="LLM reply cache (default DB/llm_cache)")
    ] = None,
    print_prompts: Annotated[bool, typer.Option(help="print the four stages and exit")] = False,
    as_json: JsonFlag = False,
) -> None:
    """Transfer a known task to a new scene; the plan is validated on the state graph."""
    from skilltransfer.task import build_messages, plan_transfer

    if max_retries < 0:
        raise LibraryError("--max-retries: must be 0 or more")
    graph = scene_from_mjcf(scene)
    with open_library(db) as lib:
        if graph.name not in lib.scene_names():
            lib.put_scene(graph)
        if print_prompts:
            ref = lib.get_task(reference)
            for m in build_messages(ref, lib.get_scene(ref.scene), lib.get_scene(graph.name), task):
                typer.echo(f"===== {m['role']} =====\n{m['content']}\n")
            return
        report = plan_transfer(
            lib,
            reference,
            graph.name,
            task,
            planner=planner,
            model=model,
            base_url=base_url,
            max_retries=max_retries,
            cache_dir=cache_dir or Path(db) / "llm_cache",
        )
    if as_json:
        _print_json(report.to_json())
    else:
        title = f"{report.planner} plan for {report.scene}: {task}"
        console.print(_subtask_table(title, report.subtasks))
        console.print(
            f"valid: {report.valid}; LLM calls: {report.llm_calls}; {report.planning_ms:.1f} ms"
        )
        for order, reason in report.violations:
            console.print(f"[red]violation at subtask {order}: {reason}[/]")
    if not report.valid:
        typer.echo(f"error: no valid plan ({len(report.violations)} violation(s))", err=True)
        raise typer.Exit(1)


@experiment_app.command("planning")
def experiment_planning(
    planner: Annotated[str, typer.Option(help="offline | llm | all")] = "offline",
    model: Annotated[str, typer.Option(help="chat model for the llm planner")] = "gpt-4o",
    base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible endpoint")] = None,
    max_retries: Annotated[int, typer.Option(help="re-asks after an invalid reply")] = 2,
    out: Annotated[Path, typer.Option(help="output directory")] = Path("runs/planning"),
    as_json: JsonFlag = False,
) -> None:
    """Share of valid and correct plans over generated scene variants, per planner."""
    from skilltransfer.experiments import run_planning, write_results

    planners = {"offline": ["offline"], "llm": ["llm"], "all": ["offline", "llm"]}.get(planner)
    if planners is None:
        raise LibraryError(f"--planner: expected offline, llm or all, not {planner!r}")
    result = run_planning(
        planners,
        model=model,
        base_url=base_url,
        max_retries=max_retries,
        cache_dir=out / "llm_cache",
    )
    js, png = write_results(result, out)
    if as_json:
        _print_json(result)
        return
    table = Table(title="task-level transfer to generated scenes", title_justify="left")
    for col in ("scene", "planner", "valid", "correct", "ms", "note"):
        table.add_column(col)
    for r in result["runs"]:
        table.add_row(
            r["scene"],
            r["planner"],
            str(r["valid"]),
            str(r["correct"]),
            str(r["planning_ms"]),
            r["reason"][:60],
        )
    console.print(table)
    for name, s in result["summary"].items():
        console.print(
            f"{name}: {s['valid']}/{s['scenes']} valid, {s['correct']}/{s['scenes']} "
            f"correct, median {s['median_planning_ms']} ms"
        )
    console.print(f"wrote {js} and {png}")


# ---- motion -----------------------------------------------------------------------------------
@motion_app.command("plan")
def motion_plan(
    db: DbOption,
    scene: Annotated[str, typer.Option(help="scene name in the library")],
    start: Annotated[tuple[float, float, float], typer.Option(help="X Y Z, m, scene frame")],
    goal: Annotated[tuple[float, float, float], typer.Option(help="X Y Z, m, scene frame")],
    resolution: Annotated[float, typer.Option(help="voxel size, m")] = 0.01,
    delta: Annotated[float, typer.Option(help="safety distance, m")] = 0.05,
    gripper_radius: Annotated[float, typer.Option(help="end-effector radius, m")] = 0.03,
    exclude: Annotated[list[str] | None, typer.Option(help="parts that are not obstacles")] = None,
    as_json: JsonFlag = False,
) -> None:
    """A* path between two points, keeping the safety distance from the scene's parts."""
    from skilltransfer.motion import build_voxel_map, plan_path

    if not 0.001 <= resolution <= 0.2:
        raise LibraryError("--resolution: expected 0.001 to 0.2 m")
    if delta < 0 or gripper_radius < 0:
        raise LibraryError("--delta and --gripper-radius must not be negative")
    with open_library(db, create=False, read_only=True) as lib:
        graph = lib.get_scene(scene)
    for name in exclude or []:
        graph.part(name)  # names the part when it does not exist
    vmap = build_voxel_map(graph, resolution, gripper_radius, exclude=tuple(exclude or ()))
    path = plan_path(vmap, start, goal, delta=delta)
    result = {
        "waypoints": [[round(float(x), 4) for x in p] for p in path.waypoints],
        "length_m": round(path.length_m, 4),
        "min_clearance_m": round(path.min_clearance_m, 4),
        "collision_loss": path.collision_loss,
        "planning_ms": round(path.planning_ms, 2),
        "voxels": list(vmap.shape),
    }
    if as_json:
        _print_json(result)
    else:
        console.print(
            f"{len(path.waypoints)} waypoints, {path.length_m:.3f} m, clearance "
            f"{path.min_clearance_m:.3f} m, loss {path.collision_loss:.2e}, "
            f"{path.planning_ms:.1f} ms on {vmap.shape} voxels"
        )


# ---- SAC baseline -----------------------------------------------------------------------------
@baseline_app.command("train-sac")
def baseline_train_sac(
    steps: Annotated[int, typer.Option(help="environment steps (the paper: 1000000)")] = 60_000,
    out: Annotated[Path, typer.Option(help="output directory")] = Path("runs/sac"),
    episode_steps: Annotated[int, typer.Option(help="steps per episode (the paper: 1000)")] = 250,
    seed: Annotated[int, typer.Option(help="random seed")] = 0,
    checkpoint_every: Annotated[
        int,
        typer.Option(help="checkpoint and drawer evaluation every N steps (0: neither)"),
    ] = 10_000,
    demos: Annotated[
        int,
        typer.Option(
            help="scripted demonstration episodes in the replay buffer first (0: the paper's SAC)"
        ),
    ] = 20,
) -> None:
    """Train SAC on "open the drawer"; saves model.zip, best_model.zip and the training curve."""
    from skilltransfer.experiments.sac_baseline import train_sac

    if steps < 1 or episode_steps < 1 or checkpoint_every < 0 or demos < 0:
        raise LibraryError(
            "--steps and --episode-steps must be positive, --checkpoint-every and --demos >= 0"
        )
    curve = train_sac(
        steps,
        out,
        episode_steps=episode_steps,
        seed=seed,
        checkpoint_every=checkpoint_every,
        demos=demos,
    )
    rewards, opened = curve["episode_rewards"], curve["episode_opened"]
    console.print(
        f"trained {steps} steps after {demos} demonstrations, {len(rewards)} episodes; the "
        f"drawer opened in {sum(opened)} training episodes, {sum(opened[-20:])} of the last 20"
    )
    for e in curve["evaluations"]:
        console.print(
            f"  evaluation at {e['steps']} steps: mean reward {e['mean_reward']}, drawer opened "
            f"{e['drawer_opened']}/{e['episodes']}"
        )
    if curve["best_model"]:
        console.print(f"best evaluation: {curve['best_model']}")
    console.print(f"wrote {out}")


@baseline_app.command("evaluate")
def baseline_evaluate(
    model: Annotated[Path, typer.Option(help="model.zip from train-sac")],
    env: Annotated[str, typer.Option(help="drawer | door")] = "door",
    episodes: Annotated[int, typer.Option(help="episodes")] = 10,
    episode_steps: Annotated[int, typer.Option(help="steps per episode")] = 250,
    as_json: JsonFlag = False,
) -> None:
    """Run a trained SAC policy as is on the drawer or the door; count successes."""
    from skilltransfer.experiments.sac_baseline import evaluate

    if env not in ("drawer", "door"):
        raise LibraryError(f"--env: expected drawer or door, not {env!r}")
    if not model.is_file():
        raise LibraryError(f"{model}: no saved SAC model")
    result = evaluate(model, env, episodes, episode_steps)
    if as_json:
        _print_json(result)
    else:
        console.print(result)


# ---- tactile ----------------------------------------------------------------------------------
@tactile_app.command("extract")
def tactile_extract(
    image: Annotated[Path, typer.Argument(help="GelSight frame (320x240 RGB; 4:3 is resized)")],
    reference: Annotated[Path | None, typer.Option(help="no-contact frame of the sensor")] = None,
    method: Annotated[str, typer.Option(help="adaptive | fixed")] = "adaptive",
    overlay_out: Annotated[Path | None, typer.Option("--overlay", help="write the figure")] = None,
    as_json: JsonFlag = False,
) -> None:
    """Contour points, Hough lines and the dominant line direction of a tactile frame."""
    import cv2

    from skilltransfer.tactile import extract, load_frame, overlay

    frame, resized = load_frame(image)
    ref = load_frame(reference)[0] if reference is not None else None
    contour = extract(frame, ref, method)  # type: ignore[arg-type]
    figure = cv2.cvtColor(overlay(frame, contour), cv2.COLOR_RGB2BGR)
    if overlay_out is not None and not cv2.imwrite(str(overlay_out), figure):
        raise LibraryError(f"--overlay: cannot write {overlay_out}")
    if resized:
        typer.echo(f"note: {image} was resized to 320x240", err=True)
    if as_json:
        _print_json(contour.to_json())
    else:
        console.print(
            f"contact: {contour.contact}; {len(contour.points)} contour points; "
            f"{len(contour.lines)} lines; dominant angle {contour.dominant_angle_deg}; "
            f"T_texture {contour.T_texture}; thresholds {contour.thresholds}"
        )


@experiment_app.command("tactile")
def experiment_tactile(
    renders: Annotated[int, typer.Option(help="taxim renders per shape")] = 20,
    seed: Annotated[int, typer.Option(help="random seed")] = 0,
    real_dir: Annotated[Path, typer.Option(help="real frames")] = Path("../shared/tactile-real"),
    out: Annotated[Path, typer.Option(help="output directory")] = Path("runs/tactile"),
    as_json: JsonFlag = False,
) -> None:
    """Table II regenerated (adaptive vs fixed thresholds), stripe angles, real frames."""
    from skilltransfer.experiments.tactile import run_tactile, write_tactile

    if renders < 1:
        raise LibraryError("--renders: must be at least 1")
    result, examples = run_tactile(renders, seed, real_dir)
    js, png = write_tactile(result, examples, out)
    if as_json:
        _print_json(result)
        return
    table = Table(
        title="Table II: contour RMSE, px (extracted->true / true->extracted)", title_justify="left"
    )
    for col in ("shape", "adaptive", "fixed"):
        table.add_column(col)
    for kind, row in result["table_ii_rmse"].items():
        table.add_row(
            kind,
            *(
                f"{row[m]['rmse_to_truth_px']} / {row[m]['rmse_from_truth_px']}"
                f" (missed {row[m]['missed']})"
                for m in ("adaptive", "fixed")
            ),
        )
    console.print(table)
    console.print(f"stripe angle: {result['stripe_angle']}")
    console.print(f"ball presses: {result['ball_presses']}")
    console.print(f"real contact: {result['real_contact']}")
    console.print(f"wrote {js} and {png}")


# ---- simulation -------------------------------------------------------------------------------
def _subtask_printer(as_json: bool):
    def show(r) -> None:
        if as_json:
            return
        mark = "[green]ok[/]" if r.ok else f"[red]failed[/]: {r.reason}"
        console.print(f"{r.order:>3} {r.action:<9} {r.actor:<8} {r.target:<14} {mark}")

    return show


def _write_media(recorder, video: Path | None, frames: Path | None) -> list[Path]:
    """Write the recorded episode; returns what was written."""
    if recorder is None:
        return []
    written = [recorder.write_mp4(video)] if video is not None else []
    if frames is not None:
        recorder.write_frames(frames)
        written.append(frames)
    return written


@sim_app.command("run-reference")
def sim_run_reference(
    scene: Annotated[Path, typer.Option(help="MJCF scene file")],
    task: Annotated[Path, typer.Option(help="task file (YAML) for that scene")],
    seed: Annotated[int, typer.Option(help="seed of the object placement")] = 0,
    db: Annotated[
        Path | None, typer.Option("--db", help="library directory (default: temp)")
    ] = None,
    video: Annotated[Path | None, typer.Option(help="write an mp4 of the episode")] = None,
    frames: Annotated[Path | None, typer.Option(help="write the frames as PNGs here")] = None,
    straight_line: Annotated[bool, typer.Option(help="straight lines instead of A*")] = False,
    as_json: JsonFlag = False,
) -> None:
    """Execute a known task in simulation step by step (Obtain applied with measured state)."""
    from skilltransfer.library.task import check_task
    from skilltransfer.sim.episode import run_episode

    graph = scene_from_mjcf(scene)
    known = load_task_file(task)
    if known.scene != graph.name:
        raise LibraryError(f"{task}: task is for scene {known.scene!r}, not {graph.name!r}")
    known = check_task(known, graph, where=str(task))
    directory = db or Path(tempfile.mkdtemp(prefix="skilltransfer-")) / "library"
    with open_library(directory) as lib:
        report, recorder, env = run_episode(
            lib,
            scene,
            known.subtasks,
            seed,
            straight_line=straight_line,
            record=video is not None or frames is not None,
            on_subtask=_subtask_printer(as_json),
        )
        env.close()
    written = _write_media(recorder, video, frames)
    if as_json:
        _print_json(report.summary())
    else:
        for p in written:
            console.print(f"wrote {p}")
        o = report.opened
        console.print(
            f"success: {report.success}; opened: "
            + (f"{o.joint} {100 * o.fraction:.0f}%" if o else "-")
            + f"; stacked: {report.stacked} ({report.cups_stacked}/{report.cups} cups)"
        )
    if not report.success:
        raise typer.Exit(1)


@experiment_app.command("transfer")
def experiment_transfer(
    episodes: Annotated[int, typer.Option(help="seeds 0..N-1, the same for every method")] = 50,
    scene: Annotated[Path | None, typer.Option(help="MJCF of the new scene")] = None,
    task: Annotated[str, typer.Option(help="the new task, in words")] = DEMO_TASK,
    sac_model: Annotated[
        list[Path] | None,
        typer.Option(help="a SAC model trained on the drawer (baseline train-sac); repeatable"),
    ] = None,
    out: Annotated[Path, typer.Option(help="output directory")] = Path("results"),
    resume: Annotated[
        bool, typer.Option(help="keep the episodes OUT/transfer.json already holds")
    ] = False,
    as_json: JsonFlag = False,
) -> None:
    """Paper Table I: ours (A* and tactile correction), without the tactile correction, with
    straight-line motion, and SAC direct transfer."""
    from rich.progress import track

    from skilltransfer.experiments.transfer import run_transfer_experiment

    if episodes < 1:
        raise LibraryError("--episodes: must be at least 1")
    for model in sac_model or []:
        if not model.is_file():
            raise LibraryError(f"{model}: no saved SAC model (see baseline train-sac)")
    scene = scene or shipped_scene(TRANSFER_SCENE)
    directory = Path(tempfile.mkdtemp(prefix="skilltransfer-")) / "library"
    with open_library(directory) as lib:
        try:
            results, js, png = run_transfer_experiment(
                lib,
                scene,
                task,
                episodes,
                out,
                sac_models=tuple(sac_model or ()),
                resume=resume,
                progress=lambda it, description: track(it, description, console=console),
            )
        except ValueError as err:
            raise LibraryError(str(err)) from err
    methods = results["methods"]
    sac_drawer = results.get("sac_on_drawer")
    if as_json:
        _print_json(
            {"methods": methods, "sac_on_drawer": sac_drawer, "json": str(js), "figure": str(png)}
        )
    else:
        table = Table(title=f"transfer to {Path(scene).stem}, {episodes} seeds")
        for col in ("method", "success", "95% Wilson"):
            table.add_column(col)
        for m in methods:
            table.add_row(
                m["method"],
                f"{m['successes']}/{m['episodes']}",
                f"[{m['wilson95'][0]:.2f}, {m['wilson95'][1]:.2f}]",
            )
        console.print(table)
        for label, m in (sac_drawer or {}).items():
            console.print(
                f"SAC ({label}) on the drawer it was trained on: {m['successes']}/"
                f"{m['episodes']} opened"
            )
        console.print(f"wrote {js} and {png}")


# ---- main job ---------------------------------------------------------------------------------


def _live_table(plan, results, title: str) -> Table:
    table = Table(title=title, title_justify="left")
    for col in ("#", "action", "actor", "target", "status"):
        table.add_column(col)
    done = {r.order: r for r in results}
    for i, st in enumerate(plan.subtasks):
        r = done.get(i)
        status = "..." if r is None else "[green]ok[/]" if r.ok else f"[red]failed[/] {r.reason}"
        table.add_row(str(i), st.action, st.actor, st.target, status)
    return table


def _run_transfer(
    scene: Path,
    task: str,
    seed: int,
    reference: str,
    planner: str,
    straight_line: bool,
    tactile: bool,
    db: Path | None,
    video: Path | None,
    out: Path | None,
    live: bool,
    **planner_options,
):
    from rich.live import Live

    from skilltransfer.experiments.transfer import plot_run, transfer_and_run

    directory = db or Path(tempfile.mkdtemp(prefix="skilltransfer-")) / "library"
    results: list = []
    state: dict = {}
    live_view = Live(console=console, auto_refresh=False) if live else nullcontext()
    with open_library(directory) as lib, live_view as view:

        def on_plan(plan) -> None:  # only called with the live view
            state["plan"] = plan
            view.update(_live_table(plan, results, f"plan for {plan.scene}: {task}"), refresh=True)

        def on_subtask(r) -> None:
            results.append(r)
            view.update(
                _live_table(state["plan"], results, f"executing in simulation (seed {seed})"),
                refresh=True,
            )

        result, recorder, env = transfer_and_run(
            lib,
            scene,
            task,
            seed,
            reference=reference,
            planner=planner,
            straight_line=straight_line,
            tactile=tactile,
            record=video is not None,
            on_plan=on_plan if live else None,
            on_subtask=on_subtask if live else None,
            **planner_options,
        )
        graph = lib.get_scene(result.plan.scene)
    if env is not None:
        env.close()
    written = []
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        report = {
            **result.summary(),
            "scene": result.plan.scene,
            "planner": planner,
            "straight_line": straight_line,
            "tactile": result.run.tactile if result.run else [],
            "plan": result.plan.to_json(),
            "seconds": result.seconds,
            "stacks": [s.model_dump() for s in result.run.stacks] if result.run else [],
            "library": str(directory),
        }
        (out / "report.json").write_text(json.dumps(report, indent=2))
        written.append(out / "report.json")
        if result.run is not None:
            written.extend(plot_run(result.run, graph, out))
    if video is not None and recorder is not None:
        written.append(recorder.write_mp4(video))
    return result, written


@app.command("run")
def run_command(
    scene: Annotated[Path, typer.Option(help="MJCF of the new scene")],
    task: Annotated[str, typer.Option(help="the new task, in words")] = DEMO_TASK,
    reference: Annotated[str, typer.Option(help="known task in the library")] = REFERENCE_TASK,
    seed: Annotated[int, typer.Option(help="seed of the object placement")] = 0,
    planner: Annotated[str, typer.Option(help="offline | llm")] = "offline",
    model: Annotated[str, typer.Option(help="chat model for --planner llm")] = "gpt-4o",
    base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible endpoint")] = None,
    straight_line: Annotated[bool, typer.Option(help="straight lines instead of A*")] = False,
    no_tactile: Annotated[
        bool, typer.Option("--no-tactile", help="skip the tactile correction before stacking")
    ] = False,
    db: Annotated[
        Path | None, typer.Option("--db", help="library directory (default: temp)")
    ] = None,
    video: Annotated[Path | None, typer.Option(help="write an mp4 of the episode")] = None,
    out: Annotated[Path | None, typer.Option(help="write report.json and plots here")] = None,
    as_json: JsonFlag = False,
) -> None:
    """Transfer the reference task to a scene, plan the motions and execute them in simulation."""
    options = {"model": model, "base_url": base_url} if planner == "llm" else {}
    result, written = _run_transfer(
        scene,
        task,
        seed,
        reference,
        planner,
        straight_line,
        not no_tactile,
        db,
        video,
        out,
        live=not as_json,
        **options,
    )
    if as_json:
        _print_json(result.summary())
    else:
        _print_outcome(result, written)
    if not result.success:
        raise typer.Exit(1)


def _print_outcome(result, written) -> None:
    s = result.summary()
    if not s["plan_valid"]:
        console.print("[red]the plan is invalid and was not executed[/]")
        for order, reason in result.plan.violations:
            console.print(f"  violation at subtask {order}: {reason}")
    o = s["opened"]
    console.print(
        f"success: {s['success']}; opened: "
        + (f"{o['joint']} {100 * o['fraction']:.0f}%" if o else "-")
        + f"; cups stacked: {s['cups_stacked']}/{s['cups']}; {result.seconds:.1f} s"
    )
    for p in written:
        console.print(f"wrote {p}")


@app.command("demo")
def demo(
    seed: Annotated[int, typer.Option(help="seed of the cup placement")] = 0,
    db: Annotated[
        Path | None, typer.Option("--db", help="library directory (default: temp)")
    ] = None,
    runs: Annotated[Path, typer.Option(help="where runs/<id>/ goes")] = Path("runs"),
    video: Annotated[bool, typer.Option(help="also write runs/<id>/episode.mp4")] = False,
) -> None:
    """The paper's transfer on embedded defaults: build the library from the drawer scene and
    task, transfer the plan to the door scene (offline planner), plan every motion with A*,
    execute it in simulation and write runs/<id>/report.json with plots."""
    directory = db or Path(tempfile.mkdtemp(prefix="skilltransfer-")) / "library"
    with open_library(directory) as lib:
        for scene in (REFERENCE_SCENE, TRANSFER_SCENE):
            if scene not in lib.scene_names():
                lib.put_scene(scene_from_mjcf(shipped_scene(scene)))
        if REFERENCE_TASK not in lib.task_names():
            lib.put_task(load_task_file(shipped_task(REFERENCE_TASK)))
        print_library(lib)
    run_id = time.strftime("%Y%m%d-%H%M%S") + f"-seed{seed}"
    out = runs / run_id
    result, written = _run_transfer(
        shipped_scene(TRANSFER_SCENE),
        DEMO_TASK,
        seed,
        REFERENCE_TASK,
        "offline",
        False,
        True,
        directory,
        out / "episode.mp4" if video else None,
        out,
        live=True,
    )
    _print_outcome(result, written)
    console.print(f"library written to [bold]{directory}[/]")
    if not result.success:
        raise typer.Exit(1)


def main() -> None:
    try:
        app()
    except SkillTransferError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
