"""Initial positioning of the occupant (Module 7): the procedure's steps (seating) and the
time-zero residuals with the equilibrium solver (equilibrium)."""

from mvma2d.positioning.equilibrium import (
    COORDINATES,
    DEFAULT_FREE,
    Equilibrium,
    Residuals,
    SolveCancelled,
    TimeZero,
    get_coordinate,
    residuals,
    set_coordinate,
    settle,
    solve_equilibrium,
)
from mvma2d.positioning.seating import (
    BalanceWeights,
    InteriorLine,
    SeriesDeflection,
    ellipse_deflection,
    hip_position_for_deflection,
    interior_line,
    leg_angles_for_deflection,
    normal_share,
    series_deflection,
    torso_angles_tangent_to_seat_back,
    upper_torso_position,
    weights_to_balance,
)

__all__ = [
    "COORDINATES", "DEFAULT_FREE", "Equilibrium", "Residuals", "TimeZero", "get_coordinate", "residuals",
    "set_coordinate", "settle", "solve_equilibrium", "SolveCancelled",
    "BalanceWeights", "InteriorLine", "SeriesDeflection", "ellipse_deflection",
    "hip_position_for_deflection", "interior_line", "leg_angles_for_deflection", "normal_share",
    "series_deflection", "torso_angles_tangent_to_seat_back", "upper_torso_position",
    "weights_to_balance",
]
