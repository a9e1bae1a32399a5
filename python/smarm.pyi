# Type stub of the compiled module smarm (python/*.cpp; docs/python.md). Units are in the
# names: _s seconds, _deg degrees, _V volts, _C °C, _MPa megapascals, _J joules.
from typing import Any, Mapping, Sequence, overload

import numpy as np
import numpy.typing as npt

__version__: str

def presets() -> list[str]:
    """The names of the built-in presets, as `smarm presets` lists them."""

class Scenario:
    """Everything that defines a run; keys are the dotted paths of `smarm run --set`."""
    @staticmethod
    def preset(name: str) -> Scenario:
        """A built-in preset by name; ValueError if there is none."""
    @staticmethod
    def load(path: str) -> Scenario:
        """A scenario JSON file; relative table files are found beside it."""
    @staticmethod
    def from_json(text: str, source: str = "<json>") -> Scenario:
        """A scenario from JSON text; `source` names it in error messages."""
    def to_json(self) -> str:
        """Every key, explicitly, as JSON text (what `smarm run FILE` runs)."""
    def __setitem__(self, key: str, value: bool | int | float | str | list[Any] | dict[str, Any]) -> None:
        """As `--set KEY=VALUE`; ValueError with the CLI's message, the scenario unchanged."""
    def __getitem__(self, key: str) -> Any:
        """The value at a dotted key, defaults included; KeyError if there is none."""
    def copy(self) -> Scenario: ...
    def __copy__(self) -> Scenario: ...
    def __deepcopy__(self, memo: dict[Any, Any]) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def duration_s(self) -> float:
        """Simulated duration, s."""
    @property
    def controller(self) -> str:
        """The controller's type."""
    @property
    def overrides(self) -> list[str]:
        """The KEY=VALUE changes made so far, as `--set` would give them."""

class Result:
    """A run: samples (NumPy views of the core's buffer), metrics, the solver's work."""
    @property
    def samples(self) -> dict[str, npt.NDArray[np.float64]]:
        """{CSV column: read-only array}: t_s (s), theta_deg (deg), voltage_V (V), …"""
    @property
    def metrics(self) -> dict[str, float | int | None]:
        """As `smarm run --json` reports them; None where undefined."""
    @property
    def solver(self) -> dict[str, int]:
        """CVODE's work: steps, rhs_evals, …, events, restarts, warnings."""
    @property
    def summary(self) -> dict[str, Any]:
        """The whole of `smarm run --json`'s object."""
    @property
    def columns(self) -> list[str]:
        """The CSV's columns, in order."""
    def to_csv(self, path: str) -> None:
        """Writes exactly what `smarm run --csv PATH` writes."""
    def __len__(self) -> int: ...

def run(scenario: Scenario, duration: float | None = None, metrics_from: float | None = None) -> Result:
    """Runs to duration_s (or `duration`, s), metrics over t >= metrics_from (s). Releases the GIL."""

class Simulator:
    """A run stepped from Python, with live changes as the workbench makes them."""
    def __init__(self, scenario: Scenario) -> None: ...
    def advance_to(self, t_s: float) -> None:
        """Integrates to t_s (s). Releases the GIL; Ctrl-C raises KeyboardInterrupt."""
    def set(self, key: str, value: bool | int | float | str) -> None:
        """A live change from now, keyed as `--set` (plant, controller, actuator, reference)."""
    @property
    def time_s(self) -> float:
        """The simulated time now, s."""
    @property
    def samples(self) -> dict[str, npt.NDArray[np.float64]]:
        """The samples so far (a copy), by CSV column."""
    def result(self) -> Result:
        """The samples so far as a Result (metrics empty)."""
    @property
    def scenario(self) -> dict[str, Any]:
        """The settings now, as a scenario dict."""
    @property
    def journal(self) -> list[dict[str, Any]]:
        """The live changes: {t_s (s), kind, after}."""
    def save_session(self, path: str) -> None:
        """Writes the run as a workbench session file."""

def replay_session(path: str) -> Result:
    """Re-simulates a session file's run to its time, as the workbench opens it."""

class SweepResult:
    """A sweep's rows, keys then metrics, as `smarm sweep`'s CSV has them."""
    @property
    def columns(self) -> dict[str, Any]:
        """{column: array} (and "error": list[str])."""
    @property
    def keys(self) -> list[str]: ...
    @property
    def shape(self) -> tuple[int, ...]:
        """Values per grid axis (then samples); the last axis varies fastest."""
    @property
    def spread(self) -> dict[str, dict[str, float]]:
        """Per metric: runs, mean, p05, p50, p95."""
    def csv(self) -> str:
        """The CSV text `smarm sweep` writes."""
    def to_csv(self, path: str) -> None: ...
    def __len__(self) -> int: ...

def sweep(
    scenario: Scenario,
    grid: Mapping[str, tuple[float, float, int] | str] = ...,
    sample: Mapping[str, str | Sequence[Any]] = ...,
    samples: int | None = None,
    seed: int = 1,
    jobs: int = 0,
    metrics_from: float | None = None,
) -> SweepResult:
    """As `smarm sweep --grid/--sample/--samples/--seed/--jobs`. Releases the GIL."""

def compare(scenario: Scenario, controllers: Sequence[str] = ..., metrics_from: float | None = None) -> dict[str, Result]:
    """As `smarm compare --controller …`: {label: Result}."""

def fit(
    log: str,
    params: Sequence[str],
    scenario: Scenario | None = None,
    fit_to: Sequence[str] = ...,
    from_s: float | None = None,
    to_s: float | None = None,
    jobs: int = 0,
    seed: int = 1,
) -> dict[str, Any]:
    """As `smarm fit LOG --param … --json`, with "scenario": the fitted Scenario."""
