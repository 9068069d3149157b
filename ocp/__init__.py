"""The optimal control problem of Papageorgiou & Steinkogler (1994), SPEC §1: scenarios, vehicle
models, missions, obstacles and an independent evaluator of J. Imports neither solver."""
from .bundled import bundled_path, bundled_scenarios, load_bundled
from .errors import ScenarioError
from .evaluator import cost_terms, evaluate_cost, gamma_table, simulate
from .loading import load_scenario, scenario_from_dict
from .results import STATUSES, SolveResult
from .scenario import ClosedLoop, Mission, MotionChange, Obstacle, Scenario, Vehicle

__all__ = ["Scenario", "ClosedLoop", "Vehicle", "Mission", "Obstacle", "MotionChange", "ScenarioError",
           "load_scenario", "scenario_from_dict", "evaluate_cost", "cost_terms", "simulate",
           "gamma_table", "SolveResult", "STATUSES", "bundled_scenarios", "bundled_path",
           "load_bundled"]
