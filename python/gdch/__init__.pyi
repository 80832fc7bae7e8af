# Type stubs of the gdch package: the extension's names and the Python-level calls.
import os
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

from ._gdch import (
    Belief as Belief,
    EstimateResult as EstimateResult,
    GameSettings as GameSettings,
    MatchResult as MatchResult,
    Node as Node,
    Outcome as Outcome,
    ResourceError as ResourceError,
    Scenario as Scenario,
    Simulation as Simulation,
    Solution as Solution,
    SolveResult as SolveResult,
    SweepResult as SweepResult,
    Tree as Tree,
    Vehicle as Vehicle,
    VehicleList as VehicleList,
    __version__ as __version__,
    assets_dir as assets_dir,
    load_games as load_games,
    load_scenario as load_scenario,
    models as models,
    parse_scenario as parse_scenario,
    settable_game_fields as settable_game_fields,
    settable_vehicle_fields as settable_vehicle_fields,
    simulate as simulate,
    solve as solve,
    tree as tree,
    version_info as version_info,
)

_Path = Union[str, os.PathLike]
_ScenarioSource = Union[_Path, Dict[str, Any], Scenario]

def load(source: _ScenarioSource) -> Scenario: ...
def validate(source: _ScenarioSource) -> None: ...
def to_dict(scenario: Scenario) -> Dict[str, Any]: ...
def sweep(scenarios: Union[_ScenarioSource, Iterable[Union[_ScenarioSource, Tuple[str, _ScenarioSource]]]],
          models: Optional[Union[str, Sequence[str]]] = None, types: Optional[Sequence[float]] = None,
          population: str = "homogeneous", speeds: Optional[Tuple[float, float, int]] = None, threads: int = 1,
          seed: int = 1, mode: str = "enumerate", samples: int = 200, max_outcomes: int = 20000,
          play: str = "uniform", shard: Optional[Tuple[int, int]] = None, out: Optional[_Path] = None,
          trajectories: bool = False) -> SweepResult: ...
def merge(folders: Iterable[_Path], out: Optional[_Path] = None) -> SweepResult: ...
def extract(path: _Path, format: str, threads: int = 0, approach_m: float = 40.0) -> List[Scenario]: ...
def match(games: Union[_Path, Iterable[Scenario]], models: Optional[Union[str, Sequence[str]]] = None,
          counting: str = "game", ambiguous: str = "lenient", nearest: str = "rms", threads: int = 0,
          one_game_per_vehicle: bool = False) -> MatchResult: ...
def estimate(games: Union[_Path, Iterable[Scenario]], models: Optional[Union[str, Sequence[str]]] = None,
             roles: str = "shared", tremble: Union[str, float] = "fit", bootstrap: int = 200, seed: int = 1,
             ambiguous: str = "lenient", threads: int = 0) -> EstimateResult: ...
def render(scenario_or_tree: Union[_ScenarioSource, Tree], format: str = "png", width: int = 1200, height: int = 900,
           level: int = 0, node: int = 0, model: str = "", types: Optional[Sequence[float]] = None,
           fit: str = "vehicles", publication: bool = False, width_cm: float = 8.5,
           palette: Optional[_Path] = None) -> bytes: ...
def read_table(csv_text: str) -> Any: ...
