"""Registry of vehicle models (SPEC §1.1).

A vehicle model is linear and time-invariant, ``x(k+1) = A x(k) + B u(k)``, which covers the
paper's models (7)-(9). Each model lives in its own module and is registered here by name, so
adding a model is one new module plus one line below.
"""
from __future__ import annotations

from .base import VehicleModel
from .double_integrator import DOUBLE_INTEGRATOR
from .single_integrator import SINGLE_INTEGRATOR

MODELS: dict[str, VehicleModel] = {
    SINGLE_INTEGRATOR.name: SINGLE_INTEGRATOR,
    DOUBLE_INTEGRATOR.name: DOUBLE_INTEGRATOR,
}


def get_model(name: str) -> VehicleModel:
    """The registered model called `name` (KeyError lists the known names)."""
    try:
        return MODELS[name]
    except KeyError:
        raise KeyError(f"unknown vehicle model {name!r}; known: {sorted(MODELS)}") from None


__all__ = ["VehicleModel", "MODELS", "get_model"]
