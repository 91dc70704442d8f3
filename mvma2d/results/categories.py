"""The output categories of Module 12 (Figures 12-2a and 12-2b)."""

from __future__ import annotations

TITLES: dict[int, str] = {
    0: "Formatted Printout of Input Quantities",
    1: "Vehicle Response",
    2: "Real Line Region Parameters",
    3: "Real Line Region Individual Line Segment Movement",
    4: "Contact Forces Including Occupant-Vehicle, Occupant-Belt, Occupant-Occupant",
    5: "Neck Reaction Forces",
    6: "Unfiltered Body Accelerations (Head, Chest, Pelvis)",
    7: "Filtered Body Accelerations (Head, Chest, Pelvis)",
    8: "Unfiltered Severity Indices",
    9: "Filtered Severity Indices",
    10: "Body Link Angles",
    11: "Body Link Angular Velocities",
    12: "Body Link Angular Accelerations",
    13: "Body Joint Coordinates",
    14: "Body Joint Velocities",
    15: "Body Joint Torques",
    16: "Body Joint Absorbed Energies",
    17: "Body Kinetic Energies",
    18: "Airbag Variables",
    19: "Airbag Contact Forces",
    20: "Airbag Center of Mass Forces and Moments",
    21: "Neck Joint Coordinates",
    22: "Shoulder Joint Coordinates",
    23: "Joint Torque Elastic Components",
    24: "Joint Torque Joint-Stop Components",
    25: "Joint Torque Friction Components",
    26: "Joint Torque Viscosity Components",
    27: "Joint Absorbed Energy Joint Stop Components",
    28: "Joint Absorbed Energy Friction Components",
    29: "Joint Absorbed Energy Viscosity Components",
    30: "Center of Mass X-Component Forces",
    31: "Center of Mass Z-Component Forces",
    32: "Center of Mass Resultant Moments",
    33: "Steering Column Coordinates",
    34: "Steering Column Generalized Coordinates",
    35: "Steering Column Forces and Moments",
    36: "Forces and Moments on Body Due to Steering Column",
    37: "Neck and Shoulder Forces",
    38: "Muscle Tension Forces",
    39: "Muscle Tension Energy Absorption",
    40: "Femur and Tibia Accelerations and Loads",
    41: "Joint Relative Angle Comparisons Against Upper and Lower Test Values",
    42: "Standard List of Quantities to be Compared Against Test Values",
    43: "Individual Type A Comparisons",
    44: "Individual Type B Comparisons",
    45: "Printer-Plots of Stick Figures",
    46: "Head Center-of-Gravity Motion",
    47: "Chest Center-of-Gravity Motion",
    48: "Hip Motion",
    49: "Joint Relative Angles",
    50: "Joint Relative Angle Velocities",
}


def slug(category: int) -> str:
    """File-name form of a category title, e.g. ``01_vehicle_response``."""
    words = "".join(ch.lower() if ch.isalnum() else " " for ch in TITLES[category]).split()
    return f"{category:02d}_" + "_".join(words[:6])


def lookup(category) -> int:
    """Category number from a number or a title (case and punctuation ignored)."""
    if isinstance(category, int) and not isinstance(category, bool):
        if category in TITLES:
            return category
        raise KeyError(f"no output category {category}; categories are 0-50 (Module 12)")
    key = "".join(ch for ch in str(category).lower() if ch.isalnum())
    for n, title in TITLES.items():
        if "".join(ch for ch in title.lower() if ch.isalnum()) == key:
            return n
    if key.isdigit():
        return lookup(int(key))
    raise KeyError(f"no output category named {category!r}")
