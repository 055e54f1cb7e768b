"""Benchmark (not a test): import time of a 100-body scene and median Require latency.

Run: .venv/bin/python benchmarks/library_bench.py
"""

from __future__ import annotations

import json
import statistics
import tempfile
import time
from pathlib import Path

from skilltransfer.library import open_library, scene_from_mjcf


def hundred_body_scene() -> str:
    """20 cabinets (cabinet + drawer on a slide + handle) and 40 free cups: 100 bodies."""
    bodies = []
    for i in range(20):
        x, y = -0.35 + 0.035 * i, 0.0
        bodies.append(f"""<body name="cab_{i}" pos="{x} {y} 0"><geom type="box" size=".015 .1 .01"/>
          <body name="drawer_{i}" pos="0 0 .03"><joint type="slide" axis="-1 0 0" range="0 .1"/>
            <geom type="box" size=".015 .09 .01"/>
            <body name="handle_{i}" pos="-.02 0 0"><geom type="box" size=".003 .03 .003"/></body>
          </body></body>""")
    for i in range(40):
        bodies.append(f"""<body name="cup_{i}" pos="{-0.35 + 0.018 * i} 0.3 0.021">
          <freejoint/><geom type="cylinder" size=".008 .02"/></body>""")
    return "<mujoco><worldbody>" + "".join(bodies) + "</worldbody></mujoco>"


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        xml = Path(tmp) / "hundred.xml"
        xml.write_text(hundred_body_scene())
        t0 = time.perf_counter()
        graph = scene_from_mjcf(xml)
        t1 = time.perf_counter()
        with open_library(Path(tmp) / "lib") as lib:
            lib.put_scene(graph)
            t2 = time.perf_counter()
            latencies = []
            for k in range(1000):
                start = time.perf_counter()
                lib.require("hundred", "grasp", "gripper", f"handle_{k % 20}")
                latencies.append(time.perf_counter() - start)
        result = {
            "bodies": len(graph.parts),
            "relations": len(graph.relations),
            "parse_ms": round(1000 * (t1 - t0), 1),
            "store_ms": round(1000 * (t2 - t1), 1),
            "import_total_ms": round(1000 * (t2 - t0), 1),
            "require_median_ms": round(1000 * statistics.median(latencies), 3),
            "require_p95_ms": round(1000 * sorted(latencies)[949], 3),
        }
        print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
