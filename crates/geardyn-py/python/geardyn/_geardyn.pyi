"""The compiled module; its public names are re-exported (and typed) by geardyn/__init__.pyi."""

from typing import Any, List, Optional, Sequence, Tuple

from geardyn import Case as Case, Run as Run, friction as friction, geometry as geometry
from geardyn import simulate as simulate, stiffness as stiffness

__version__: str
SWEEP_COLUMNS: List[str]

def _sweep_plan(vary: Sequence[str]) -> List[Tuple[int, str, List[Tuple[str, str]]]]: ...
def _sweep_case(
    case: Case, index: int, id: str, values: Sequence[Tuple[str, str]]
) -> Tuple[str, List[Tuple[str, float]], Optional[str]]: ...
def _case_from_state(text: str, path: str) -> Case: ...
def _run_from_state(summary: Any, names: List[str], units: List[str], arrays: List[Any]) -> Run: ...
