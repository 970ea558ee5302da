# Type stubs of the sailcone package (PEP 561; checked by `mypy --strict` on examples/python,
# the CTest test Python.Mypy). Units are SI and angles radians, except names ending in _deg.
# Jobs that return a command's JSON document return it as a dict (JsonDict).
from os import PathLike
from typing import Any, Callable, Literal, Mapping, Sequence, overload

import numpy as np
import numpy.typing as npt

__version__: str
EQUILIBRIUM_IDS: tuple[str, ...]

JsonDict = dict[str, Any]
#: A config: a file's path, or the parsed JSON as a dict.
Config = str | PathLike[str] | Mapping[str, Any]
#: progress(done, total), called between the steps of a long call.
Progress = Callable[[int, int], object] | None
FloatArray = npt.NDArray[np.float64]

class AnalysisError(RuntimeError): ...

class Case:
    """A sailcraft in its orbit: the coefficients every analysis uses."""

    coefficients: dict[str, float]  # tau_am, tau_sm, tau_gm [N m], inertias [kg m^2], orbit_rate [rad/s]
    description: str
    origin: str
    source: str
    sun_direction: str
    @staticmethod
    def from_file(path: str | PathLike[str]) -> Case: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> Case: ...
    def params(self) -> JsonDict: ...
    def to_dict(self) -> JsonDict: ...

class Equilibrium:
    """One equilibrium of the sail normal at one spin (Eqs. 28-31) with its verdict (57-64)."""

    type: str
    variant: str
    id: str
    signed_id: str
    cos_beta_sign: int
    beta: float  # [rad]
    phi: float  # [rad]
    n_L: FloatArray  # [-] LVLH (r, v, o)
    margins: dict[str, Any]  # [N m]
    omega_n: float  # [rad/s]
    spin_ratio: float  # [-]
    verdict: str
    stable: bool
    method: str
    numerical: JsonDict | None

class Table(dict[str, Any]):
    """A dict of equal-length numpy columns, also readable as attributes."""

    split: dict[str, list[str]]
    def __getattr__(self, name: str) -> Any: ...
    def columns_1d(self) -> dict[str, npt.NDArray[Any]]: ...
    def to_frame(self) -> Any: ...  # a pandas.DataFrame

class EquilibriumTable(Table):
    method: str
    @property
    def id(self) -> npt.NDArray[np.str_]: ...
    @property
    def signed_id(self) -> npt.NDArray[np.str_]: ...
    def where(self, signed_id: str) -> npt.NDArray[np.bool_]: ...

class Bifurcation:
    """The bifurcation diagram of a case (Fig. 4)."""

    method: str
    reason: str
    spin_ratio_min: float
    spin_ratio_max: float
    grid: FloatArray
    branches: list[dict[str, Any]]
    type_i_thresholds: dict[str, Any] | None
    branch_ends: dict[str, Any] | None
    type_ii_stable: dict[str, Any] | None
    zero_spin_inside: bool
    table: EquilibriumTable | None
    def branch(self, signed_id: str) -> dict[str, Any]: ...
    def columns(self) -> dict[str, npt.NDArray[Any]]: ...
    def to_frame(self) -> Any: ...  # a pandas.DataFrame of bifurcation.csv
    def plot(self, ax: Any = ..., y: Literal["cos_beta", "beta"] = ...) -> Any: ...

class Result(dict[str, Any]):
    """A job's result: the command's JSON document (a dict, also read as attributes), printed
    as the command prints it; to_frame() gives the rows of its CSV file."""

    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> JsonDict: ...
    def columns(self) -> dict[str, npt.NDArray[Any]]: ...
    def to_frame(self) -> Any: ...  # a pandas.DataFrame with the CSV file's columns

class PeriodicResult(Result): ...
class ContinuationResult(Result): ...
class BifurcationCurveResult(Result): ...
class EquilibriumBranchesResult(Result): ...
class MinDampingResult(Result): ...
class SeasonResult(Result): ...
class MonteCarloResult(Result): ...
class MinGainResult(Result): ...
class Params(Result): ...
class TradeSummary(Result): ...

class Linearization(dict[str, Any]):
    def __getattr__(self, name: str) -> Any: ...
    def columns(self) -> dict[str, npt.NDArray[Any]]: ...
    def to_frame(self) -> Any: ...  # modes.csv

class RootLocus(dict[str, Any]):
    def __getattr__(self, name: str) -> Any: ...
    def columns(self) -> dict[str, npt.NDArray[Any]]: ...
    def to_frame(self) -> Any: ...  # root_locus.csv

class Simulation(Table):
    """One attitude run as numpy columns; printed as `sailcone simulate` prints it."""

def paper_example() -> Case: ...
def equilibria(case: Case, spin_ratio: float, verify: bool = ..., damping_gain: float = ...) -> list[Equilibrium]: ...
def equilibria_grid(case: Case, spin_ratios: npt.ArrayLike, damping_gain: float = ...) -> EquilibriumTable: ...
def bifurcation(case: Case, spin_min: float | None = ..., spin_max: float | None = ..., points: int = ...,
                damping_gain: float = ...) -> Bifurcation: ...
def verify(case: Case, mode: Literal["grid", "random"] = ..., spin_min: float | None = ...,
           spin_max: float | None = ..., points: int = ..., random_sets: int = ..., seed: int = ...,
           random_spins: int = ..., damping_gain: float = ...) -> JsonDict: ...
def min_gain(case: Case, target: str | None = ..., beta: float | None = ..., phi: float | None = ...,
             spin_ratio: float | None = ..., gain: str | None = ..., unique_range: tuple[float, float] | None = ...,
             damping_gain: float = ..., branch_spin_ratios: npt.ArrayLike | None = ..., beta_deg: float | None = ...,
             phi_deg: float | None = ...) -> MinGainResult: ...
def robust_gain(case: Case, uncertainty: Config, pointing_tol_deg: float, target: str | None = ...,
                beta: float | None = ..., phi: float | None = ..., spin_ratio: float | None = ...,
                damping_gain: float = ..., beta_deg: float | None = ..., phi_deg: float | None = ...) -> MinGainResult: ...
def simulate(config: Config) -> Simulation: ...
def monte_carlo(config: Config, runs: int | None = ..., seed: int | None = ..., threads: int | None = ...,
                progress: Progress = ...) -> MonteCarloResult: ...
def trade(config: Config, threads: int | None = ..., progress: Progress = ...) -> tuple[Any, TradeSummary]: ...
def linearize(config: Config, spin_ratio: float | None = ..., target: str | None = ...) -> Linearization: ...
def root_locus(config: Config, gain: str, from_: float, to: float, points: int = ..., target: str | None = ...,
               spin_ratio: float | None = ...) -> RootLocus: ...
def periodic(config: Config, progress: Progress = ...) -> PeriodicResult: ...
@overload
def continue_response(config: Config, parameter: str, from_: float, to: float, start: str | int | None = ...,
                      max_points: int | None = ..., max_step: float | None = ..., progress: Progress = ...,
                      all_branches: Literal[False] = ..., parameter2: None = ..., follow: None = ...,
                      from2: None = ..., to2: None = ...) -> ContinuationResult: ...
@overload
def continue_response(config: Config, parameter: str, from_: float, to: float, start: str | int | None = ...,
                      max_points: int | None = ..., max_step: float | None = ..., progress: Progress = ...,
                      *, all_branches: Literal[True], parameter2: None = ..., follow: None = ...,
                      from2: None = ..., to2: None = ...) -> EquilibriumBranchesResult: ...
@overload
def continue_response(config: Config, parameter: str, from_: float, to: float, start: str | int | None = ...,
                      max_points: int | None = ..., max_step: float | None = ..., progress: Progress = ...,
                      all_branches: Literal[False] = ..., *, parameter2: str, follow: str | None = ...,
                      from2: float | None = ..., to2: float | None = ...) -> BifurcationCurveResult: ...
def min_damping(config: Config, gain_from: float | None = ..., gain_to: float | None = ...,
                rotation_from: float | None = ..., rotation_to: float | None = ..., points: int = ...,
                max_points: int = ..., rotation_from_deg: float | None = ..., rotation_to_deg: float | None = ...,
                progress: Progress = ...) -> MinDampingResult: ...
def season(config: Config, step_days: float = ..., from_: str | None = ..., to: str | None = ...,
           uncertainty: Config | None = ..., pointing_tol: float | None = ..., pointing_tol_deg: float | None = ...,
           progress: Progress = ...) -> SeasonResult: ...
def report(config: str | PathLike[str], out: str | PathLike[str] = ..., points: int = ...,
           threads: int | None = ..., progress: Progress = ...) -> JsonDict: ...
def params(case: Case) -> Params: ...
def init(kind: str, path: str | PathLike[str] | None = ...) -> str: ...
def records_frame(columns: Mapping[str, Any]) -> Any: ...

__all__: list[str]
