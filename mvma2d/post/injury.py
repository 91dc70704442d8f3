"""Injury criteria from acceleration histories: HIC, severity index, 3 ms values.

The MVMA 2-D output processor computed the Head Injury Criterion and Severity
Indices from filtered or unfiltered accelerations (slide 12-10) and listed
them among the eighteen standard injury indicators of Figure 12-9, whose item
11 is the "chest resultant acceleration at the center of gravity (3 msec
average)". These functions take one history each: time [s] and acceleration
[g] (the resultant or a component; the caller chooses and filters). Records
may be unevenly sampled; between samples the acceleration is taken as linear.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

#: Chest "3 ms" window [s].
THREE_MS = 0.003

# Relative slack on the HIC window: sample times built by step counting put
# t[150] - t[0] at 0.015000000000000001 s, which must still count as 15 ms.
_WINDOW_SLACK = 1e-9
# Pruning bounds are inflated by this much so that rounding in a bound never
# discards a pair that would win.
_BOUND_SLACK = 1e-9


class HICResult(NamedTuple):
    """Head Injury Criterion and the interval that attains it."""

    value: float  #: HIC [-] (g^2.5 s)
    t1: float     #: interval start [s] (nan when no interval has a positive mean)
    t2: float     #: interval end [s]


def _history(t, a) -> tuple[np.ndarray, np.ndarray]:
    """Checked float64 copies of a time history."""
    t = np.asarray(t, dtype=float)
    a = np.asarray(a, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"t: expected a 1-D array of at least 2 times, got shape {t.shape}")
    if a.shape != t.shape:
        raise ValueError(f"a: expected the shape of t {t.shape}, got {a.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError("t: times must be finite")
    if not np.all(np.isfinite(a)):
        raise ValueError("a: accelerations must be finite")
    if not np.all(np.diff(t) > 0):
        raise ValueError("t: times must be strictly increasing")
    return np.ascontiguousarray(t), np.ascontiguousarray(a)


def _cumulative(t: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Cumulative trapezoid integral of a from t[0], exact for linear a [g s]."""
    v = np.zeros_like(a)
    np.cumsum(0.5 * (a[1:] + a[:-1]) * np.diff(t), out=v[1:])
    return v


@numba.njit(cache=True, nogil=True)
def _hic_search(t, v, v_after, a_after, span, floor):  # pragma: no cover - compiled
    """Best pair (i, j) of R = dV^5 / dt^3 (HIC squared), first in (i, j) order.

    v_after[j] = max(v[j:]) and a_after[i] = max(a[i:]) give exact bounds that
    skip whole rows and end rows early; ``floor``, a value of R known to be
    attained, makes them bite from the first row.
    """
    n = t.size
    best = floor
    bi = -1
    bj = -1
    for i in range(n - 1):
        vi = v[i]
        # any pair from i: HIC = dV * mean^1.5 <= (max V - V_i) * (max a)^1.5
        head = v_after[i + 1] - vi
        amax = a_after[i]
        if head <= 0.0 or amax <= 0.0:
            continue
        if head * head * amax * amax * amax * (1.0 + _BOUND_SLACK) <= best:
            continue
        ti = t[i]
        for j in range(i + 1, n):
            dt = t[j] - ti
            if dt > span:
                break
            dt3 = dt * dt * dt
            # every later j: dV <= max(v[j:]) - V_i and the duration only grows
            room = v_after[j] - vi
            if room <= 0.0:
                break
            room2 = room * room
            if room2 * room2 * room * (1.0 + _BOUND_SLACK) <= best * dt3:
                break
            dv = v[j] - vi
            if dv > 0.0:
                dv2 = dv * dv
                if dv2 * dv2 * dv > best * dt3:
                    best = dv2 * dv2 * dv / dt3
                    bi = i
                    bj = j
    return bi, bj


def _hic_floor(t, v, span) -> float:
    """A little below the best R over pairs 2^k samples apart: a cheap start."""
    best = 0.0
    n, k = t.size, 1
    while k < n:
        dv = v[k:] - v[:-k]
        dt = t[k:] - t[:-k]
        ok = (dv > 0) & (dt <= span)
        if not np.any(ok):
            if dt.min() > span:
                break
        else:
            best = max(best, float(np.max(dv[ok] ** 5 / dt[ok] ** 3)))
        k *= 2
    # below, so that the search meets the winning pair again and keeps the
    # first of equal pairs
    return best * (1.0 - 1e-6)


def hic(t, a, window: float | None = None) -> HICResult:
    """Head Injury Criterion of an acceleration history.

    HIC = max over t1 < t2 of (t2 - t1) [ (1 / (t2 - t1)) int_t1^t2 a dt ]^2.5,
    with t2 - t1 <= ``window`` when given (0.015 s for HIC15 and 0.036 s for
    HIC36 as 49 CFR 571.208 S6.2 defines them); ``None`` searches the whole
    record, as the original's HIC did. Intervals whose mean acceleration is
    not positive do not count.

    Parameters
    ----------
    t : array_like
        Strictly increasing times [s].
    a : array_like
        Acceleration [g], usually the head resultant.
    window : float, optional
        Longest interval [s]; a relative slack of 1e-9 absorbs the rounding
        of sample times.

    Returns
    -------
    HICResult
        ``(value, t1, t2)``; value 0 and nan times when no interval has a
        positive mean.

    Notes
    -----
    The integral is the cumulative trapezoid (exact for the linearly
    interpolated record) and the search is exact over every pair of sample
    points, first pair in (t1, t2) order on ties. Rows of pairs are skipped
    or cut short by exact bounds, so a pulse costs about O(n m), m the samples
    per window (per HIC interval when ``window`` is None): 0.05 s for a
    20000-sample head pulse. A record whose level holds or rises to its end
    is the O(n^2) worst case, 0.3-0.5 s for n = 20000 with no window.

    The continuous optimum of the interpolated record may lie between
    samples. Where it is interior (the window not binding, or the window a
    multiple of a uniform step) HIC is stationary there, so the sampled value
    falls short by second order: relatively at most about
    (dt^2 / 8) (2.5 (|a'(t1)| + |a'(t2)|) / (abar D) + 2.4 / D^2), with
    D = t2 - t1, abar the mean over it and dt the largest step near t1, t2.
    For a 10 ms half-sine sampled at 0.1 ms that is 3.8e-4 (found: 2.3e-4;
    the interpolated record's own HIC is another 2.1e-4 below the sine's). A
    binding window that is not a multiple of the step can cost up to one
    step of duration, a first-order loss of about dt / window.
    """
    t, a = _history(t, a)
    if window is None:
        span = np.inf
    else:
        window = float(window)
        if not (np.isfinite(window) and window > 0):
            raise ValueError(f"window: expected a positive duration [s] or None, got {window}")
        span = window * (1.0 + _WINDOW_SLACK)
    v = _cumulative(t, a)
    v_after = np.maximum.accumulate(v[::-1])[::-1].copy()
    a_after = np.maximum.accumulate(a[::-1])[::-1].copy()
    i, j = _hic_search(t, v, v_after, a_after, span, _hic_floor(t, v, span))
    if i < 0:
        return HICResult(0.0, float("nan"), float("nan"))
    d = t[j] - t[i]
    return HICResult(float(d * ((v[j] - v[i]) / d) ** 2.5), float(t[i]), float(t[j]))


def severity_index(t, a) -> float:
    """Gadd Severity Index of an acceleration history.

    SI = int |a|^2.5 dt over the whole record (Gadd's weighted impulse; the
    original printed head and chest indices, items 12-14 of Figure 12-9).

    Parameters
    ----------
    t : array_like
        Strictly increasing times [s].
    a : array_like
        Acceleration [g].

    Returns
    -------
    float
        SI [-] (g^2.5 s).

    Notes
    -----
    Trapezoid rule on the samples of |a|^2.5, not the exact integral of the
    interpolated record: on a segment from 0 to A it counts A^2.5 dt / 2
    where the interpolant gives A^2.5 dt / 3.5. The difference is O(dt^2)
    for a smooth pulse.
    """
    t, a = _history(t, a)
    w = np.abs(a) ** 2.5
    return float(np.sum(0.5 * (w[1:] + w[:-1]) * np.diff(t)))


def _integral_at(t, a, v, x):
    """Integral of the interpolated a from t[0] to each x [g s]."""
    k = np.clip(np.searchsorted(t, x, side="right") - 1, 0, t.size - 2)
    s = x - t[k]
    h = t[k + 1] - t[k]
    return v[k] + a[k] * s + 0.5 * (a[k + 1] - a[k]) / h * s * s


def _running_average_max(t, a, w):
    """Largest mean of the interpolated a over [s, s + w], s continuous [g]."""
    last = t[-1] - w
    # F(s) = V(s + w) - V(s) is quadratic between the starts where s or s + w
    # meets a sample, so its maximum is at one of them or where F' = 0.
    s = np.concatenate((t[t <= last], t[t - w >= t[0]] - w, [t[0], last]))
    s = np.unique(np.clip(s, t[0], last))
    v = _cumulative(t, a)
    best = (_integral_at(t, a, v, s + w) - _integral_at(t, a, v, s)).max()
    if s.size > 1:
        g = np.interp(s + w, t, a) - np.interp(s, t, a)  # F'(s), linear on each piece
        up = (g[:-1] > 0) & (g[1:] < 0)
        if np.any(up):
            g0, g1 = g[:-1][up], g[1:][up]
            x = s[:-1][up] + g0 / (g0 - g1) * np.diff(s)[up]
            best = max(best, (_integral_at(t, a, v, x + w) - _integral_at(t, a, v, x)).max())
    return float(best / w)


def _time_at_or_above(t, a, level, strict):
    """Time [s] the interpolated a spends >= level (> level when strict)."""
    lo = np.minimum(a[:-1], a[1:])
    hi = np.maximum(a[:-1], a[1:])
    h = np.diff(t)
    flat = hi == lo
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        frac = np.clip((hi - level) / (hi - lo), 0.0, 1.0)
    frac[flat] = (lo[flat] > level) if strict else (lo[flat] >= level)
    return float(np.sum(h * frac))


def _cumulative_clip(t, a, w):
    """Highest level the interpolated a reaches or exceeds for a total of w [g]."""
    levels = np.unique(a)
    # time at or above a level never grows with the level: bisect the samples
    lo, hi = 0, levels.size - 1  # holds: time(levels[lo]) >= w
    if _time_at_or_above(t, a, levels[hi], strict=False) >= w:
        return float(levels[hi])
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if _time_at_or_above(t, a, levels[mid], strict=False) >= w:
            lo = mid
        else:
            hi = mid
    # between two sample values the time is linear in the level; flat
    # stretches at levels[lo] make it jump there
    above = _time_at_or_above(t, a, levels[lo], strict=True)
    if above < w:
        return float(levels[lo])
    below = _time_at_or_above(t, a, levels[hi], strict=False)
    return float(levels[lo] + (above - w) / (above - below) * (levels[hi] - levels[lo]))


def covers_duration(t, duration: float = THREE_MS) -> bool:
    """Whether the sample times ``t`` [s] span at least ``duration`` [s] (a rounding error short counts)."""
    t = np.asarray(t, dtype=float)
    return t.size > 1 and t[-1] - t[0] >= duration * (1.0 - _WINDOW_SLACK)


def three_ms(t, a, method: str = "cumulative", duration: float = THREE_MS) -> float:
    """Chest "3 ms" acceleration of a history.

    Parameters
    ----------
    t : array_like
        Strictly increasing times [s], spanning at least ``duration``.
    a : array_like
        Acceleration [g], usually the chest resultant.
    method : {"cumulative", "average"}
        ``"cumulative"``: the modern 3 ms clip, the highest level that a
        reaches or exceeds for a cumulative ``duration`` (49 CFR 571.208:
        60 g "except for intervals whose cumulative duration is not more
        than 3 milliseconds"). ``"average"``: the largest mean of a over any
        interval of length ``duration``, the "3 msec average" of the
        original's Figure 12-9, item 11 (the tutorial says no more about it).
    duration : float
        Window [s]; 0.003 by default.

    Returns
    -------
    float
        The value [g].

    Notes
    -----
    Both are exact for the linearly interpolated record, with the window
    free to start between samples: "cumulative" bisects the sample values
    for the time spent at or above a level (piecewise linear in the level)
    and solves within the bracket, O(n log n); "average" checks every start
    where the running integral's quadratic pieces meet and their stationary
    points, O(n log n). For a single-peaked pulse the average is at least
    the clip (the time above the clip level is then one 3 ms interval);
    separate peaks can make the clip the larger.
    """
    if method not in ("cumulative", "average"):
        raise ValueError(f"method: expected 'cumulative' or 'average', got {method!r}")
    t, a = _history(t, a)
    duration = float(duration)
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"duration: expected a positive duration [s], got {duration}")
    if not covers_duration(t, duration):
        raise ValueError(f"t: the record spans {t[-1] - t[0]} s, shorter than duration {duration} s")
    w = min(duration, t[-1] - t[0])
    if method == "cumulative":
        return _cumulative_clip(t, a, w)
    return _running_average_max(t, a, w)
