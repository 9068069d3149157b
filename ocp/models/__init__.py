"""Registry of vehicle models (SPEC §1.1, §1.1b).

A model is a `VehicleModel` of the general dynamics x(k+1) = f[x(k), u(k)] (2), owning its
dimensions, its equations (NumPy, compiled, CasADi) and its Jacobian products. Each model lives
in its own module and is registered here by name: adding a model is one new module plus one
line below, or one `register_model` call for a model defined outside the package.
"""
from __future__ import annotations

from .base import VEHICLE_KEYS, CompiledModel, VehicleModel
from .bicycle import BICYCLE
from .double_integrator import DOUBLE_INTEGRATOR
from .single_integrator import SINGLE_INTEGRATOR
from .unicycle import UNICYCLE
from .unicycle_acc import UNICYCLE_ACC

MODELS: dict[str, VehicleModel] = {}


def register_model(model: VehicleModel) -> VehicleModel:
    """Make `model` known by its name to scenarios, solvers and checks (returns it).

    Re-registering a name replaces the model (a test or a notebook may redefine one)."""
    if not isinstance(model, VehicleModel):
        raise TypeError(f"register_model takes a VehicleModel, got {type(model).__name__}")
    MODELS[model.name] = model
    return model


def get_model(name: str) -> VehicleModel:
    """The registered model called `name` (KeyError lists the known names)."""
    try:
        return MODELS[name]
    except KeyError:
        raise KeyError(f"unknown vehicle model {name!r}; known: {sorted(MODELS)}") from None


for _model in (SINGLE_INTEGRATOR, DOUBLE_INTEGRATOR, UNICYCLE, UNICYCLE_ACC, BICYCLE):
    register_model(_model)

__all__ = ["VehicleModel", "CompiledModel", "VEHICLE_KEYS", "MODELS", "get_model", "register_model"]
