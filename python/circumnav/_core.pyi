"""Type stubs of circumnav's compiled core (see ``help(circumnav)``)."""

from os import PathLike
from typing import Any, Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

class ScenarioError(ValueError):
    """A scenario, sweep or parameter that cannot be used: the command
    line's message (file, key, value, rule)."""

ScenarioLike = Union["Scenario", str, PathLike]
#: A law: a built-in law's name, or ``f(position, target_position,
#: target_velocity, t) -> (vx, vy)``.
LawLike = Union[str, Callable[[Tuple[float, float], Tuple[float, float], Tuple[float, float], float], Sequence[float]]]

class Scenario:
    """A scenario; parameters by the sweeps' key paths, in file units."""

    @staticmethod
    def preset(name: str) -> "Scenario": ...
    @staticmethod
    def load(path: Union[str, PathLike]) -> "Scenario": ...
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> "Scenario": ...
    @staticmethod
    def parameters() -> list[str]: ...
    @staticmethod
    def choice_parameters() -> list[str]: ...
    def to_toml(self) -> str: ...
    def save(self, path: Union[str, PathLike]) -> None: ...
    def choices(self, path: str) -> Tuple[str, list[str]]: ...
    def copy(self) -> "Scenario": ...
    def __getitem__(self, path: str) -> Union[float, str, list[str]]: ...
    def __setitem__(self, path: str, value: Union[float, str, Sequence[str]]) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def laws(self) -> list[str]: ...
    @laws.setter
    def laws(self, names: Sequence[str]) -> None: ...
    @property
    def steps(self) -> int: ...

def names() -> dict[str, list[str]]: ...
def presets() -> list[Tuple[str, str]]: ...
def _field(
    scenario: ScenarioLike,
    law: str,
    part: str,
    x: npt.NDArray[np.floating[Any]],
    y: npt.NDArray[np.floating[Any]],
    t: float = 0.0,
    out: Optional[Tuple[npt.NDArray[np.floating[Any]], npt.NDArray[np.floating[Any]]]] = None,
) -> Tuple[npt.NDArray[np.floating[Any]], npt.NDArray[np.floating[Any]]]: ...
def run(
    scenario: ScenarioLike,
    laws: Optional[Sequence[LawLike]] = None,
    series: bool = False,
    threads: Optional[int] = None,
) -> dict[str, Any]: ...
def batch(
    scenario: ScenarioLike,
    law: str,
    x: npt.NDArray[np.float64],
    y: npt.NDArray[np.float64],
    heading_deg: npt.NDArray[np.float64],
    precision: str = "f32",
    steps: Optional[int] = None,
    stop_when_final: bool = True,
) -> dict[str, Any]: ...
def basin(
    scenario: ScenarioLike,
    law: str,
    grid: int = 32,
    headings: int = 8,
    extent: Optional[Sequence[float]] = None,
    precision: str = "f32",
) -> dict[str, Any]: ...
def singular_points(
    scenario: ScenarioLike,
    law: str,
    part: str = "total",
    t: float = 0.0,
    cells: int = 64,
    extent: Optional[Sequence[float]] = None,
) -> list[dict[str, Any]]: ...
def sweep_csv(
    sweep: Union[str, PathLike],
    shard: Optional[Tuple[int, int]] = None,
    threads: Optional[int] = None,
) -> str: ...
def sweep_points(sweep: Union[str, PathLike]) -> int: ...
def merge_csv(parts: Sequence[str]) -> str: ...
