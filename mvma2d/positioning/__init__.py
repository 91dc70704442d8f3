"""Initial positioning of the occupant (Module 7)."""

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
    "BalanceWeights", "InteriorLine", "SeriesDeflection", "ellipse_deflection",
    "hip_position_for_deflection", "interior_line", "leg_angles_for_deflection", "normal_share",
    "series_deflection", "torso_angles_tangent_to_seat_back", "upper_torso_position",
    "weights_to_balance",
]
