"""ISO/TS 18571 objective rating (mvma2d.post.correlation): closed forms on synthetic signals, and
objective-rating-metrics, an independent implementation, on the same pairs."""

import json
import subprocess

import numpy as np
import pytest

from mvma2d.post.correlation import iso18571

T = np.arange(0.0, 0.1, 1e-4)                       # 100 ms at the standard's 10 kHz


def pulse(start, width, height=100.0):
    return height * np.where((T > start) & (T < start + width), np.sin(np.pi * (T - start) / width), 0.0)


REFERENCE = pulse(0.02, 0.04)


def test_identical_signals_rate_one():
    rating = iso18571(T, REFERENCE, T, REFERENCE)
    assert rating[:5] == (1.0, 1.0, 1.0, 1.0, 1.0) and rating.shift == 0.0 and rating.grade == "excellent"


def test_a_late_copy_loses_phase_and_corridor_but_keeps_magnitude_and_slope():
    rating = iso18571(T, REFERENCE, T, pulse(0.025, 0.04))
    assert rating.shift == pytest.approx(0.005)                  # 5 ms late
    assert rating.phase == pytest.approx(1 - 50 / (0.2 * 1000))   # 50 of the 200 samples allowed
    assert rating.magnitude == pytest.approx(1.0) and rating.slope == pytest.approx(1.0)   # to rounding
    assert rating.corridor < 1.0 and rating.overall < 1.0


def test_a_scaled_copy_keeps_its_phase_and_loses_slope_as_the_closed_form_says():
    rating = iso18571(T, REFERENCE, T, 1.2 * REFERENCE)
    assert rating.shift == 0.0 and rating.phase == 1.0
    assert rating.slope == pytest.approx((2.0 - 0.2) / 2.0)     # slope error 0.2 of 2
    assert 0.6 <= rating.magnitude < 1.0                       # warping can only lower the 0.2 error


@pytest.mark.parametrize("offset, expected", [(0.03, 1.0), (0.6, 0.0), (0.275, 0.25)])
def test_the_corridor_score_of_a_constant_offset(offset, expected):
    """Inside the inner corridor (0.05 of the peak) 1, outside the outer (0.5) 0, halfway
    ((0.5 - 0.275) / 0.45)^2."""
    rating = iso18571(T, REFERENCE, T, REFERENCE + offset * 100.0)
    assert rating.corridor == pytest.approx(expected)


def test_curves_that_share_no_time_or_a_zero_reference_are_refused():
    with pytest.raises(ValueError, match="share no time"):
        iso18571(T, REFERENCE, T + 1.0, REFERENCE)
    with pytest.raises(ValueError, match="zero throughout"):
        iso18571(T, 0 * T, T, REFERENCE)


ORACLE = """
import json, sys
import numpy as np
from objective_rating_metrics.rating import ISO18571
out = []
for r, c in json.loads(sys.stdin.read()):
    t = np.arange(len(r)) * 1e-4
    iso = ISO18571(np.column_stack([t, r]), np.column_stack([t, c]))
    out.append([iso.overall_rating(-1), iso.corridor_rating(-1), iso.phase_rating(-1),
                iso.magnitude_rating(-1), iso.slope_rating(-1)])
print(json.dumps(out))
"""


def test_the_rating_equals_objective_rating_metrics_on_the_same_pairs():
    # pyisomme's environment holds objective-rating-metrics, on which it depends
    from tests.results.test_isomme_pyisomme import pyisomme_python

    python = pyisomme_python()
    noise = np.random.default_rng(1).normal(0.0, 2.0, T.size)
    pairs = [(REFERENCE, 1.2 * REFERENCE), (REFERENCE, pulse(0.025, 0.04)),
             (REFERENCE, pulse(0.018, 0.05, 80.0) + noise), (REFERENCE, pulse(0.03, 0.03)),
             (pulse(0.01, 0.06) - pulse(0.04, 0.03, 60.0), pulse(0.012, 0.055) - pulse(0.045, 0.025, 50.0))]
    ran = subprocess.run([python, "-c", ORACLE], input=json.dumps([[r.tolist(), c.tolist()] for r, c in pairs]),
                         capture_output=True, text=True, timeout=600)
    assert ran.returncode == 0, ran.stderr[-2000:]
    for (r, c), theirs in zip(pairs, json.loads(ran.stdout)):
        ours = iso18571(T, r, T, c)
        np.testing.assert_allclose(ours[:5], theirs, rtol=0, atol=1e-9)
