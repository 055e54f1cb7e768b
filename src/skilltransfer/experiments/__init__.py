"""The paper's experiments as commands (``skilltransfer experiment ...``).

Built: the planning experiment (task-level transfer to generated scenes) and the tactile
experiment (Table II). Planned: the transfer comparison with the SAC baseline (issue 7).
"""

from skilltransfer.experiments.planning import run_planning, write_results
from skilltransfer.experiments.scene_variants import Variant, planning_variants

__all__ = ["Variant", "planning_variants", "run_planning", "write_results"]
