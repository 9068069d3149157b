"""The rolling horizon concept of Sec. IV in closed loop: a true world of unpredictably moving
obstacles, a controller that re-plans every kappa steps from measurements only, and the
closed-loop metrics. Any solver of the registry can be the controller."""
from .controller import ClosedLoopRun, Plan, plan_scenario, run_closed_loop, shifted
from .controllers import get_controller
from .metrics import metrics
from .world import RandomMotion, World

__all__ = ["World", "RandomMotion", "run_closed_loop", "ClosedLoopRun", "Plan", "plan_scenario",
           "shifted", "get_controller", "metrics"]
