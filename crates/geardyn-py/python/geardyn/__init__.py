"""geardyn: spur-gear pair dynamics — geometry, mesh stiffness, friction, faults, vibration.

The Python face of the geardyn library (SPEC §8): the same case files, the same pipeline and
the same numbers as the ``geardyn`` command line, with runs as numpy arrays::

    import geardyn as gd
    case = gd.Case.from_file("examples/paper.toml")
    run = gd.simulate(case)                # releases the GIL while it integrates
    run["dte_m"]                           # float64 ndarray, the dynamic transmission error, m
    run.summary["dynamic_factor"]          # the summary.json of the CLI, as a dict
    gd.sweep(case, vary={"fault.0.fraction": [0.1, 0.2]}, executor=client.get_executor())
    gd.dataset("examples/dataset.toml")    # a labelled data set as a pyarrow Table
    gd.response(case, "10000:28000:60")    # frequency response (harmonic balance), a dict

Units: the case keys carry their engineering unit in the name (``module_mm``, ``speed_rpm``);
every result is SI, its unit in its name (``dte_m``, ``mesh_force_n``, ``t_s``).
"""

from geardyn._errors import CaseError
from geardyn._geardyn import (
    Case,
    Run,
    __version__,
    friction,
    geometry,
    response,
    simulate,
    stiffness,
)
from geardyn._dataset import dataset
from geardyn._sweep import sweep

__all__ = [
    "Case",
    "CaseError",
    "Run",
    "__version__",
    "dataset",
    "friction",
    "geometry",
    "response",
    "simulate",
    "stiffness",
    "sweep",
]
