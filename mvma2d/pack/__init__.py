"""The only bridge from the deck into the core: ``pack(deck)`` -> a Model of SI arrays.

``model.py`` packs the linkage, joints, neck, shoulder, muscles, head force, vehicle motion and
time control; ``belts.py`` the belt system (and routes its belts for a posture), with
``advanced_belts.py`` the advanced system's segments, pieces, links, rings and reels;
``contacts.py`` the ellipses, regions and card 106 interactions (with the start position's
penetrations); ``materials.py`` the Module 6 materials and curves. Everything outside
this package imports from here.
"""

from mvma2d.pack.belts import BELT_NAMES, BeltModel, BeltRoute, belt_issues, belt_model, belt_routes
from mvma2d.pack.contacts import (
    ContactModel,
    initial_deflections,
    material_reach,
    start_penetrations,
)
from mvma2d.pack.materials import MaterialArrays, pack_materials, shared_controls, webbing_in_strain
from mvma2d.pack.model import (
    FRICTION_RAMP_LIMIT,
    AppliedForces,
    ForceModel,
    Model,
    StateLayout,
    TimeControl,
    gravity_si,
    linkage_parameters,
    pack,
    stable_friction_thresholds,
    vehicle_at,
)

__all__ = ["BELT_NAMES", "BeltModel", "BeltRoute", "belt_issues", "belt_model", "belt_routes", "ContactModel",
           "initial_deflections", "material_reach", "start_penetrations", "MaterialArrays", "pack_materials",
           "shared_controls", "webbing_in_strain", "FRICTION_RAMP_LIMIT", "AppliedForces", "ForceModel", "Model",
           "StateLayout", "TimeControl", "gravity_si", "linkage_parameters", "pack", "stable_friction_thresholds",
           "vehicle_at"]
