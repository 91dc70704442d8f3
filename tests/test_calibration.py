"""calibrate(): targets resampled onto reference times, a fit that recovers known fields of
Example 1, what it reports of its conditioning, and the same fit serially and on a LocalCluster."""

import math

import numpy as np
import pandas as pd
import pytest

import mvma2d
from mvma2d.calibration import FAILED, Target, calibrate, target_residuals
from mvma2d.sweeps import with_field
from tests.conftest import DECKS

KNEE_BAR = 'regions."KNEE BAR".segments[0].motion[0]'
HIP = {"ellipse": "HIP", "segment": "CUSHION LINE 1"}
TRUTH = {KNEE_BAR + ".xa": 36.62, KNEE_BAR + ".xb": 39.29, "friction[0].mu0": 0.25}
BOUNDS = {KNEE_BAR + ".xa": (34.62, 38.62), KNEE_BAR + ".xb": (37.29, 41.29), "friction[0].mu0": (0.1, 0.5)}


@pytest.fixture(scope="module")
def example_1():
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


@pytest.fixture(scope="module")
def hip_channels(example_1):
    """The HIP on CUSHION LINE 1 over 0-90 ms of Example 1 as it is: the synthetic 'test'."""
    t = mvma2d.simulate(example_1).table(4)
    t = t[(t.ellipse == "HIP") & (t.segment == "CUSHION LINE 1") & (t["time [ms]"] <= 90.0)]
    return t[["time [ms]", "normal force [lb]", "position", "contact x [in]"]].reset_index(drop=True)


def hip_targets(channels):
    return [Target(channels, 4, "normal force [lb]", where=HIP),
            Target(channels, 4, "position", where=HIP),
            Target(channels, 4, "contact x [in]", where=HIP, scale=1.0)]


def test_a_target_resamples_the_run_onto_the_reference_times(example_1, tmp_path):
    result = mvma2d.simulate(example_1)
    head = result.table(46)[["time [ms]", "head x [in]"]]
    # a reference between the output times, shifted by 0.5 in, read from a CSV of its own names
    times = np.array([2.5, 12.5, 47.5])
    expected = np.interp(times, head["time [ms]"], head["head x [in]"])
    path = tmp_path / "test.csv"
    pd.DataFrame({"t": times, "x": expected + 0.5}).to_csv(path, index=False)
    target = Target(path, 46, "head x [in]", reference_column="x", time_column="t", weight=2.0, scale=0.25)
    np.testing.assert_allclose(target.simulated(result), expected, rtol=0, atol=1e-12)
    # (sim - ref) / scale x weight = -0.5 / 0.25 x 2
    np.testing.assert_allclose(target_residuals(result, [target]), -4.0, rtol=0, atol=1e-9)
    # a reference time beyond the run counts as a failure, not as zero
    late = Target(pd.DataFrame({"time [ms]": [10.0, 1e4], "head x [in]": [0.0, 0.0]}), 46, "head x [in]")
    assert target_residuals(result, [late])[1] == FAILED


def test_a_target_that_names_what_is_not_there_says_so(example_1):
    with pytest.raises(ValueError, match="no column 'force'"):
        Target(pd.DataFrame({"time [ms]": [0.0], "f": [1.0]}), 4, "force")
    result = mvma2d.simulate(example_1)
    ref = pd.DataFrame({"time [ms]": [0.0, 5.0], "normal force [lb]": [1.0, 2.0]})
    with pytest.raises(ValueError, match="no column 'normal forse"):
        Target(ref, 4, "normal forse [lb]", reference_column="normal force [lb]").simulated(result)
    with pytest.raises(ValueError, match="no rows with ellipse = 'HIPP'"):
        Target(ref, 4, "normal force [lb]", where={"ellipse": "HIPP"}).simulated(result)
    with pytest.raises(ValueError, match="positive"):
        Target(ref, 4, "normal force [lb]", weight=0.0)


def test_calibrate_checks_its_bounds_and_targets_before_running(example_1, hip_channels):
    targets = hip_targets(hip_channels)
    with pytest.raises(ValueError, match="lower < upper"):
        calibrate(example_1, {"friction[0].mu0": (0.5, 0.1)}, targets, client=False)
    with pytest.raises(ValueError, match="outside its bounds"):
        calibrate(example_1, {"friction[0].mu0": (0.3, 0.5)}, targets, client=False)
    with pytest.raises(KeyError):
        calibrate(example_1, {"friction[0].mu9": (0.1, 0.5)}, targets, client=False)
    late = pd.DataFrame({"time [ms]": [10.0, 250.0], "position": [0.3, 0.3]})
    with pytest.raises(ValueError, match="after the run's end"):
        calibrate(example_1, {"friction[0].mu0": (0.1, 0.5)}, Target(late, 4, "position", where=HIP),
                  client=False)


@pytest.fixture(scope="module")
def recovered(example_1, hip_channels):
    start = {KNEE_BAR + ".xa": 36.12, KNEE_BAR + ".xb": 39.69, "friction[0].mu0": 0.17}
    deck = example_1
    for key, value in start.items():
        deck = with_field(deck, key, value)
    return start, deck, calibrate(deck, BOUNDS, hip_targets(hip_channels), client=False)


def test_calibrate_recovers_three_perturbed_fields_of_example_1(recovered):
    """The knee bar's two ends moved 0.5 and 0.4 in and the cushion's plowing friction mu0 from .25
    to .17 are fitted back from the HIP's normal force, position and contact point.

    The tolerance comes from the conditioning. Where the model can reproduce the targets exactly,
    the fit x lies a Gauss-Newton step -J+ r from the zero-residual point, so that, linearized,
    |x_j - truth_j| <= ||r|| sqrt((J^T J)^-1_jj) = standard error_j sqrt(m - n) (Cauchy-Schwarz on
    the j-th row of J+). Twice that allows for a Jacobian of finite differences on a piecewise smooth
    response. The fit cannot go below the residuals' noise (a part in 1e9 of a field changes them
    by ~1e-4: chaotic amplification of rounding through stick-slip and contact onsets), so the
    bound must also be small against the offsets for the test to mean anything: under 5 % of each
    (measured: 3.5 % for mu0, the errors themselves a tenth of their bounds)."""
    start, deck, fit = recovered
    p = fit.parameters
    m, n = len(fit.residuals), len(p)
    for key, truth in TRUTH.items():
        bound = 2.0 * p.loc[key, "standard error"] * math.sqrt(m - n)
        assert bound < 0.05 * abs(start[key] - truth), key
        assert abs(p.loc[key, "fitted"] - truth) <= bound, key
        assert not p.loc[key, "at bound"]
    assert (fit.targets["RMS after"] < 0.01 * fit.targets["RMS before"]).all()
    # the fitted deck is the starting deck with the fitted values, and the start is not changed
    back = fit.deck
    for key in TRUTH:
        assert with_field(fit.deck, key, p.loc[key, "fitted"]) == fit.deck
        back = with_field(back, key, start[key])
    assert back == deck
    assert with_field(deck, KNEE_BAR + ".xa", start[KNEE_BAR + ".xa"]) == deck
    assert fit.condition < 1e3
    assert 0.0 < fit.noise < 1e-3


def test_the_residual_table_is_the_targets_before_and_after(recovered, hip_channels):
    _, _, fit = recovered
    force = fit.residuals[fit.residuals.target == hip_targets(hip_channels)[0].label]
    np.testing.assert_array_equal(force["reference"], hip_channels["normal force [lb]"])
    rms_after = np.sqrt(np.mean(((force["after"] - force["reference"]) / force["reference"].abs().max()) ** 2))
    assert rms_after == pytest.approx(fit.targets["RMS after"].iloc[0], rel=1e-9)


def test_a_field_the_targets_do_not_see_is_reported_not_fitted(example_1, hip_channels):
    """The roof header is never reached before 90 ms: its field moves no target, the sensitivity
    table says so, the Jacobian is singular, and the field stays where it started."""
    roof = 'regions."ROOF HEADER".segments[0].motion[0].za'
    fit = calibrate(example_1, {roof: (-43.0, -41.0), "friction[0].mu0": (0.1, 0.5)},
                    hip_targets(hip_channels), client=False, max_evaluations=3)
    assert (fit.sensitivity.loc[roof] == 0.0).all()
    assert (fit.sensitivity.loc["friction[0].mu0"] > 0.0).all()
    assert fit.condition == math.inf
    assert fit.parameters.loc[roof, "fitted"] == -42.0


def test_a_local_cluster_gives_the_serial_fit_bit_for_bit(example_1, hip_channels):
    """The Jacobian's runs go to the workers as one batch; the fit does not depend on where they ran."""
    from dask.distributed import Client, LocalCluster

    deck = with_field(example_1, "friction[0].mu0", 0.2)
    free = {"friction[0].mu0": (0.1, 0.5), KNEE_BAR + ".xb": (37.29, 41.29)}
    targets = hip_targets(hip_channels)
    serial = calibrate(deck, free, targets, client=False, max_evaluations=4)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        parallel = calibrate(deck, free, targets, client=client, max_evaluations=4)
    pd.testing.assert_frame_equal(serial.parameters, parallel.parameters, check_exact=True)
    pd.testing.assert_frame_equal(serial.residuals, parallel.residuals, check_exact=True)
    assert serial.runs == parallel.runs
