"""How well one signal matches another: the ISO/TS 18571 objective rating.

The rating compares a comparison curve c (a simulation) with a reference r (a test) sampled
alike (10 kHz, over the evaluation interval), by four scores between 0 and 1:

* corridor Z: the mean over the samples of 1 inside the inner corridor |c - r| < a0 max|r|,
  0 outside the outer one |c - r| > b0 max|r|, and ((b0 max|r| - |c - r|) / ((b0 - a0) max|r|))^kz
  between (a0 = 0.05, b0 = 0.5, kz = 2);
* phase E_P: c shifted against r by up to 20 % of the samples, left first, to the shift n that
  maximises the correlation coefficient of the overlapping parts (a larger shift only where the
  coefficient is strictly larger); E_P = 1 - |n| / (0.2 N) (0 beyond);
* magnitude E_M: the shifted curves aligned by dynamic time warping (squared differences; steps
  (1, 0), (0, 1), (1, 1) of weight 1; a Sakoe-Chiba band of |i - j| < ceil(0.1 N)), the error
  e = sum |c_w - r_w| / sum |r_w| and E_M = 1 - e / 0.5 (0 beyond);
* slope E_S: the shifted curves' central-difference derivatives, smoothed by a 9-sample moving
  mean (the first and last four samples by the mean of the first or last 1, 3, 5, 7), the error
  e = sum |c' - r'| / sum |r'| and E_S = 1 - e / 2 (0 beyond);

and the overall rating R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S. Identical curves rate 1;
ISO/TS 18571 grades R > 0.94 excellent, > 0.8 good, > 0.58 fair, else poor.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

SAMPLING = 1e-4          # [s]: the standard's 10 kHz
INNER, OUTER, CORRIDOR_EXPONENT = 0.05, 0.5, 2.0
MAX_SHIFT = 0.2          # of the curve's samples
MAGNITUDE_LIMIT, SLOPE_LIMIT = 0.5, 2.0
DTW_BAND = 0.1           # of the curve's samples
WEIGHTS = (0.4, 0.2, 0.2, 0.2)
GRADES = ((0.94, "excellent"), (0.8, "good"), (0.58, "fair"), (0.0, "poor"))


class Rating(NamedTuple):
    """ISO/TS 18571 scores of a comparison curve against a reference (module docstring)."""

    overall: float       #: R, the weighted sum
    corridor: float      #: Z
    phase: float         #: E_P
    magnitude: float     #: E_M
    slope: float         #: E_S
    shift: float         #: the time shift [s] of the best correlation (positive: the comparison is late)
    correlation: float   #: the correlation coefficient at that shift

    @property
    def grade(self) -> str:
        """The standard's words for the overall rating."""
        return next(word for limit, word in GRADES if self.overall > limit or limit == 0.0)


def resample(t_reference, reference, t_comparison, comparison, *, interval=None, dt: float = SAMPLING):
    """Both curves linearly interpolated onto one grid of step ``dt`` [s] over ``interval``
    (default: where both are defined); returns (t, r, c)."""
    tr, r = np.asarray(t_reference, float), np.asarray(reference, float)
    tc, c = np.asarray(t_comparison, float), np.asarray(comparison, float)
    start, end = interval if interval is not None else (max(tr[0], tc[0]), min(tr[-1], tc[-1]))
    if not end > start:
        raise ValueError(f"the curves share no time: reference {tr[0]:g}-{tr[-1]:g} s, comparison "
                         f"{tc[0]:g}-{tc[-1]:g} s")
    t = start + dt * np.arange(int(math.floor((end - start) / dt + 1e-9)) + 1)
    return t, np.interp(t, tr, r), np.interp(t, tc, c)


def corridor_score(r: np.ndarray, c: np.ndarray) -> float:
    scale = float(np.max(np.abs(r)))
    inner, outer = INNER * scale, OUTER * scale
    d = np.abs(c - r)
    with np.errstate(invalid="ignore", divide="ignore"):
        between = ((outer - d) / (outer - inner)) ** CORRIDOR_EXPONENT
    score = np.where(d < inner, 1.0, np.where(d > outer, 0.0, between))
    return float(np.mean(score))


def best_shift(r: np.ndarray, c: np.ndarray) -> tuple[int, float]:
    """The shift n (samples; positive: c is late, so c[n:] meets r[:-n]) of the largest
    correlation coefficient within 20 % of the samples, left before right, the smallest shift
    where the largest is shared; and that coefficient."""
    best, shift = _correlation(r, c), 0
    for k in range(1, int(math.floor(len(r) * MAX_SHIFT)) + 1):
        for n, rho in ((k, _correlation(r[:-k], c[k:])), (-k, _correlation(r[k:], c[:-k]))):
            if rho > best:
                best, shift = rho, n
    return shift, best


def _correlation(a: np.ndarray, b: np.ndarray) -> float:
    a, b = a - a.mean(), b - b.mean()
    norm = math.sqrt(float(a @ a) * float(b @ b))
    return float(a @ b) / norm if norm > 0 else (1.0 if np.array_equal(a, b) else 0.0)


def overlap(r: np.ndarray, c: np.ndarray, shift: int) -> tuple[np.ndarray, np.ndarray]:
    """The parts of r and c that meet once c is moved back by ``shift`` samples."""
    if shift > 0:
        return r[:-shift], c[shift:]
    if shift < 0:
        return r[-shift:], c[:shift]
    return r, c


def phase_score(shift: int, n: int) -> float:
    limit = n * MAX_SHIFT
    return 1.0 if shift == 0 else max(0.0, (limit - abs(shift)) / limit)


@numba.njit(cache=True, nogil=True)
def _warp(r, c, band):  # pragma: no cover - compiled
    """Dynamic time warping of r and c within |i - j| < band: the aligned index pairs (k, 2),
    from the end back, and their count."""
    n, m = r.size, c.size
    cost = np.full((n, m), np.inf)
    for i in range(n):
        for j in range(max(0, i - band + 1), min(m, i + band)):
            d = (r[i] - c[j]) ** 2
            if i == 0 and j == 0:
                cost[i, j] = d
                continue
            prior = np.inf
            if i > 0:
                prior = min(prior, cost[i - 1, j])
            if j > 0:
                prior = min(prior, cost[i, j - 1])
            if i > 0 and j > 0:
                prior = min(prior, cost[i - 1, j - 1])
            cost[i, j] = d + prior
    path = np.empty((n + m, 2), dtype=np.int64)
    i, j, k = n - 1, m - 1, 0
    while True:
        path[k, 0], path[k, 1] = i, j
        k += 1
        if i == 0 and j == 0:
            break
        # the predecessor of least cost; the diagonal first where costs tie
        best_i, best_j, best = i, j, np.inf
        if i > 0 and j > 0 and cost[i - 1, j - 1] < best:
            best_i, best_j, best = i - 1, j - 1, cost[i - 1, j - 1]
        if i > 0 and cost[i - 1, j] < best:
            best_i, best_j, best = i - 1, j, cost[i - 1, j]
        if j > 0 and cost[i, j - 1] < best:
            best_i, best_j, best = i, j - 1, cost[i, j - 1]
        i, j = best_i, best_j
    return path, k


def magnitude_score(r: np.ndarray, c: np.ndarray) -> float:
    band = int(math.ceil(DTW_BAND * len(r)))
    path, k = _warp(np.ascontiguousarray(r), np.ascontiguousarray(c), band)
    rw, cw = r[path[:k, 0]], c[path[:k, 1]]
    size = float(np.sum(np.abs(rw)))
    error = float(np.sum(np.abs(cw - rw))) / size if size > 0 else (0.0 if np.array_equal(rw, cw) else np.inf)
    return 1.0 if error == 0 else max(0.0, (MAGNITUDE_LIMIT - error) / MAGNITUDE_LIMIT)


def smoothed_slope(y: np.ndarray, dt: float) -> np.ndarray:
    """Central-difference derivative through a 9-sample moving mean; the first and last four
    samples the mean of the first (last) 1, 3, 5 and 7 derivatives."""
    d = np.gradient(y, dt)
    out = np.empty_like(d)
    out[4:-4] = np.convolve(d, np.full(9, 1.0 / 9.0), mode="valid")
    for k, width in enumerate((1, 3, 5, 7)):
        out[k] = d[:width].mean()
        out[-1 - k] = d[-width:].mean()
    return out


def slope_score(r: np.ndarray, c: np.ndarray, dt: float) -> float:
    rs, cs = smoothed_slope(r, dt), smoothed_slope(c, dt)
    size = float(np.sum(np.abs(rs)))
    error = float(np.sum(np.abs(cs - rs))) / size if size > 0 else (0.0 if np.array_equal(rs, cs) else np.inf)
    return 1.0 if error <= 0 else max(0.0, (SLOPE_LIMIT - error) / SLOPE_LIMIT)


def iso18571(t_reference, reference, t_comparison, comparison, *, interval=None, dt: float = SAMPLING) -> Rating:
    """ISO/TS 18571 rating of ``comparison`` against ``reference``.

    Parameters
    ----------
    t_reference, reference : array_like
        The reference (a test) [s] and its values.
    t_comparison, comparison : array_like
        The comparison (a simulation) [s] and its values, in the reference's unit.
    interval : (float, float), optional
        The evaluation interval [s]; default where both are defined.
    dt : float
        The common sampling step [s]; the standard's is 1e-4 (10 kHz).

    Returns
    -------
    Rating
    """
    t, r, c = resample(t_reference, reference, t_comparison, comparison, interval=interval, dt=dt)
    if len(t) < 20:
        raise ValueError(f"{len(t)} samples of {dt:g} s in common: too few to rate (20 at least)")
    if not np.any(r):
        raise ValueError("the reference is zero throughout: nothing to rate against")
    corridor = corridor_score(r, c)
    shift, rho = best_shift(r, c)
    rs, cs = overlap(r, c, shift)
    scores = (corridor, phase_score(shift, len(r)), magnitude_score(rs, cs), slope_score(rs, cs, dt))
    overall = float(sum(w * s for w, s in zip(WEIGHTS, scores)))
    return Rating(overall, *scores, shift * dt, rho)
