"""Figure 13-18: Tutorial Example 1's vehicle response, every printed row.

Reference values are read from the tutorial's table as extracted (uncorrected)
in validation/reference/example1_vehicle_response.csv.

Tolerances. The table prints two decimals, so a cell carries up to +-0.005 of
rounding. Our vehicle motion integrates the piecewise-linear pulse exactly
(to round-off); the original integrated it with its 1 ms Runge-Kutta step,
exact for a linear pulse except across table points that fall between steps
(13.5 and 21.5 ms), where Simpson weighting of a kink leaves errors of about
0.01 in the last printed digit. Hence 0.02 in for displacement and 0.02 mph
for velocity. Accelerations are table values interpolated at the printed
times, with no integration at all: 0.01 g (twice the rounding) suffices.
"""

import pandas as pd
import pytest

import mvma2d
from tests.conftest import DECKS

#: Printed cells that disagree with the exact integral by one misread digit
#: (validation/reference/README.md; OCR confuses 8 and 0, 3 and 1, 5 and 6): time [ms] ->
#: (column, printed, corrected).
OCR_DAMAGED = {
    5.0: ("x_vel_mph", 28.09, 28.89),
    10.0: ("x_accel_g", -11.80, -11.88),
    30.0: ("x_vel_mph", 21.00, 21.80),
    45.0: ("x_accel_g", -29.04, -29.84),
    85.0: ("x_accel_g", -3.16, -3.36),
}
TOLERANCE = {"x_disp_in": 0.02, "x_vel_mph": 0.02, "x_accel_g": 0.01}
OURS = {"x_disp_in": "horizontal displacement [in]", "x_vel_mph": "horizontal velocity [mph]",
        "x_accel_g": "horizontal acceleration [g]"}
ZERO = {"z_disp_in": "vertical displacement [in]", "z_vel_ft_s": "vertical velocity [ft/s]",
        "z_accel_g": "vertical acceleration [g]", "pitch_deg": "pitch angle [deg]",
        "pitch_vel_rad_s": "pitch velocity [rad/s]", "pitch_accel_rad_s2": "pitch acceleration [rad/s^2]"}


@pytest.fixture(scope="module")
def ours():
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    return mvma2d.simulate(deck).table(1).set_index("time [ms]")


@pytest.fixture
def printed(reference):
    return pd.read_csv(reference / "example1_vehicle_response.csv").set_index("time_ms")


def test_figure_13_18_has_every_printed_time(ours, printed):
    assert list(printed.index) == pytest.approx(list(ours.index))
    assert len(printed) == 41


@pytest.mark.parametrize("column", list(TOLERANCE))
def test_figure_13_18_horizontal_motion(ours, printed, column):
    tol = TOLERANCE[column]
    for t, row in printed.iterrows():
        expected = row[column]
        damaged = OCR_DAMAGED.get(t)
        if damaged and damaged[0] == column:
            assert expected == damaged[1]  # the table really prints the damaged value
            expected = damaged[2]
        assert ours.loc[t, OURS[column]] == pytest.approx(expected, abs=tol), f"{column} at {t} ms"


def test_figure_13_18_ocr_damaged_cells_are_real_misprints(ours):
    """Each damaged cell misses the exact value by far more than its tolerance; its correction does not."""
    for t, (column, printed_value, corrected) in OCR_DAMAGED.items():
        value = ours.loc[t, OURS[column]]
        assert abs(value - printed_value) > 5 * TOLERANCE[column]
        assert value == pytest.approx(corrected, abs=TOLERANCE[column])


@pytest.mark.parametrize("column", list(ZERO))
def test_figure_13_18_vertical_and_pitch_are_zero(ours, printed, column):
    assert (printed[column] == 0).all()
    assert (ours[ZERO[column]] == 0).all()
