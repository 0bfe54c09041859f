"""What to draw and how: the options that draw() takes as arguments and the command line
(cli.py) parses, one object for the drawing code (draw_folder and what it calls)."""

from dataclasses import dataclass, field

from ._common import KINDS


@dataclass
class DrawOptions:
    run_dir: str                     # a run or sweep folder
    out: "str | None" = None         # the figure folder; None: RUN_DIR/figures
    formats: list = field(default_factory=lambda: ["png"])
    only: list = field(default_factory=lambda: list(KINDS))  # figure kinds
    dpi: float = 100.0
    workers: int = 0                 # 0: one process per idle core
    base_setpoint: "float | None" = None   # a reference line in the set-point figures
    se_multiplier: float = 1.96      # half-width of the profile bands, in standard errors
    per_case: "bool | None" = None   # sweeps: None draws per-case figures for few cases
