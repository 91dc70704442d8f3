"""Calibration: fit deck fields to reference channels by least squares, on the sweep engine.

A :class:`Target` pairs a reference channel (times [ms] and values, from a test or a printed table,
as a DataFrame or a CSV file) with a column of one result category, optionally one row group of it
(``where={"ellipse": "HIP", "segment": "CUSHION LINE 1"}`` for an interaction of category 4). Its
residuals are the simulated column resampled linearly onto the reference times, less the
reference, over the target's ``scale`` (default the reference's largest magnitude), times its
``weight``: dimensionless, so that forces and positions weigh alike, and with ``scale`` set to a
channel's tolerance a residual of 1 is one tolerance.

:func:`calibrate` minimizes half the sum of their squares over the free fields within their bounds
with ``scipy.optimize.least_squares`` (trust-region reflective). Its Jacobian is a central
difference of ``step`` (default 1 %) of each field's bound range, one-sided at a bound; its 2n
runs go as one batch to the sweep's :class:`~mvma2d.sweeps.Engine` (in parallel on Dask). The step
is not the machine's epsilon because a run's residuals carry noise: contact onsets and stick-slip
amplify rounding, so that a part in 1e9 (or 1e12) of a knee bar coordinate changes the residuals of
Example 1's hip by an RMS of about 1e-4 (measured), and a difference over 1e-5 in is all noise;
over 1 % of the range it is within a few per cent of the derivative. A run that fails (a
SimulationError, or a variant that is no valid deck) gets the residual :data:`FAILED` at every
point, which the trust region rejects.

The fit reports what can be trusted of it. ``standard error`` is the usual asymptotic
approximation ``sqrt(s^2 (J^T J)^-1)`` with ``s^2 = 2 cost / (m - n)``; it assumes independent
residuals of equal variance, which the samples of one time history are not, so it is optimistic.
``noise error`` is what the residuals' measured noise alone allows: the fit's floor, however well
the model could fit. The ``correlation`` of the fitted fields and the ``condition`` number of the
range-scaled Jacobian say whether the targets determine the fields at all; the ``sensitivity``
table says which field moves which target. Fitting Example 1's own run back from three perturbed
fields (tests/test_calibration.py) ends at about twice the noise floor, each field within a
tenth of the linear bound ``||r|| sqrt((J^T J)^-1_jj)``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from mvma2d.deck.model import Deck
from mvma2d.sweeps import Engine, _child_path, simulate_variant, with_field

__all__ = ["Target", "Calibration", "calibrate", "target_residuals", "FAILED"]

#: the residual at every reference point of a run that failed, far above any fit's
FAILED = 100.0
#: the move of each field, as a fraction of its bound range, that measures the residuals' noise
NUDGE = 1e-9


@dataclass
class Target:
    """One reference channel and the result column it is compared with.

    Parameters
    ----------
    reference : DataFrame or path
        The reference channel: a time column [ms] and a value column (a CSV file is read once).
    category : int
        The result category of the simulated column.
    column : str
        Its column, e.g. ``"normal force [lb]"``.
    where : dict, optional
        The row group of a long category, e.g. ``{"ellipse": "HIP", "segment": "CUSHION LINE 1"}``.
    weight : float
        Multiplies the target's residuals.
    reference_column : str, optional
        The reference's value column; default ``column``.
    time_column : str
        The reference's time column [ms].
    scale : float, optional
        What one unit of residual is, in the column's units; default the reference's largest
        magnitude.
    name : str, optional
        The target's label in the tables; default the column and the row group.
    """

    reference: pd.DataFrame | str | Path
    category: int
    column: str
    where: Mapping[str, str] = field(default_factory=dict)
    weight: float = 1.0
    reference_column: str | None = None
    time_column: str = "time [ms]"
    scale: float | None = None
    name: str = ""

    def __post_init__(self):
        ref = self.reference
        if not isinstance(ref, pd.DataFrame):
            ref = pd.read_csv(ref)
        value = self.reference_column or self.column
        missing = [c for c in (self.time_column, value) if c not in ref.columns]
        if missing:
            raise ValueError(f"target {self.label}: the reference has no column {missing[0]!r} "
                             f"(it has {', '.join(map(repr, ref.columns))})")
        ref = ref[[self.time_column, value]].apply(pd.to_numeric, errors="coerce").dropna()
        if ref.empty:
            raise ValueError(f"target {self.label}: the reference has no numeric rows")
        self.reference = ref.reset_index(drop=True)
        self.times = ref[self.time_column].to_numpy(dtype=float)
        self.values = ref[value].to_numpy(dtype=float)
        if self.scale is None:
            self.scale = float(np.abs(self.values).max()) or 1.0
        if not (math.isfinite(self.scale) and self.scale > 0 and math.isfinite(self.weight) and self.weight > 0):
            raise ValueError(f"target {self.label}: scale and weight must be positive and finite")

    @property
    def label(self) -> str:
        return self.name or " ".join([self.column, *(f"{k}={v}" for k, v in self.where.items())])

    def simulated(self, result) -> np.ndarray:
        """The simulated column resampled onto the reference times (NaN beyond the run)."""
        table = result.table(self.category)
        for key, value in self.where.items():
            if key not in table.columns:
                raise ValueError(f"target {self.label}: category {self.category} has no column {key!r}")
            table = table[table[key] == value]
        if self.column not in table.columns:
            raise ValueError(f"target {self.label}: category {self.category} has no column {self.column!r} "
                             f"(it has {', '.join(map(repr, table.columns))})")
        if table.empty:
            raise ValueError(f"target {self.label}: category {self.category} has no rows with "
                             + ", ".join(f"{k} = {v!r}" for k, v in self.where.items()))
        return np.interp(self.times, table["time [ms]"].to_numpy(dtype=float),
                         table[self.column].to_numpy(dtype=float), left=np.nan, right=np.nan)


def target_residuals(result, targets: list[Target]) -> np.ndarray:
    """Every target's weighted, scaled residuals for one result, concatenated in target order."""
    parts = []
    for target in targets:
        r = target.weight * (target.simulated(result) - target.values) / target.scale
        parts.append(np.where(np.isfinite(r), r, FAILED))
    return np.concatenate(parts) if parts else np.zeros(0)


def _variant_residuals(deck: Deck, fields: Mapping, targets: list[Target], size: int) -> np.ndarray:
    """The engine's task: residuals of one variant, :data:`FAILED` everywhere if it did not complete."""
    _, result = simulate_variant(deck, fields)
    return np.full(size, FAILED) if result is None else target_residuals(result, targets)


@dataclass
class Calibration:
    """What :func:`calibrate` found.

    Attributes
    ----------
    deck : Deck
        The deck with the fitted values (the starting deck is not changed).
    parameters : DataFrame
        Per free field: start, fitted, lower, upper, standard error, noise error (the standard error
        that the residuals' noise alone gives, ``noise sqrt((J^T J)^-1)``: how closely the targets
        can fix the field however well the model fits), at bound.
    targets : DataFrame
        Per target: its points and the RMS of its scaled, weighted residuals before and after.
    sensitivity : DataFrame
        Fields x targets: the RMS over the target's points of the linear change of its residuals
        when the field moves over its whole bound range, at the fit.
    correlation : DataFrame
        The fitted fields' correlation, from ``(J^T J)^-1``.
    condition : float
        The condition number of the Jacobian with each column scaled by its field's bound range.
    noise : float
        The residuals' run-to-run noise at the fit: the RMS change of a residual when a field moves
        by a part in 1e9 of its range, over the square root of 2 (the median over the fields).
    residuals : DataFrame
        Per reference point: target, time [ms], reference, simulated before and after.
    runs : int
        Simulations run.
    optimizer : scipy.optimize.OptimizeResult
    """

    deck: Deck
    parameters: pd.DataFrame
    targets: pd.DataFrame
    sensitivity: pd.DataFrame
    correlation: pd.DataFrame
    condition: float
    noise: float
    residuals: pd.DataFrame
    runs: int
    optimizer: object


def calibrate(deck: Deck, free: Mapping[str, tuple[float, float]], targets: list[Target] | Target, *,
              client=None, x0: Mapping[str, float] | None = None, step: float = 1e-2,
              max_evaluations: int = 30) -> Calibration:
    """Fit the free fields of ``deck`` to the targets within their bounds.

    Parameters
    ----------
    deck : Deck
        The starting deck (not changed).
    free : dict
        Field key paths (as :func:`mvma2d.sweep` names them) to their ``(lower, upper)`` bounds.
    targets : Target or list of Target
    client : None, False, str or dask.distributed.Client
        Where the runs go, as for :func:`mvma2d.sweep`: ``None`` a LocalCluster of this machine's
        cores, an address or a Client that cluster, ``False`` serially in this process.
    x0 : dict, optional
        Starting values of some free fields; default the deck's own.
    step : float
        Difference step as a fraction of each field's bound range.
    max_evaluations : int
        Largest number of residual evaluations the optimizer makes (each Jacobian adds two runs per
        free field).

    Returns
    -------
    Calibration
    """
    from scipy.optimize import least_squares

    targets = [targets] if isinstance(targets, Target) else list(targets)
    if not targets:
        raise ValueError("calibrate: no targets")
    keys = list(free)
    if not keys:
        raise ValueError("calibrate: no free fields")
    lower = np.array([free[k][0] for k in keys], dtype=float)
    upper = np.array([free[k][1] for k in keys], dtype=float)
    bad = [k for k, a, b in zip(keys, lower, upper, strict=True) if not (math.isfinite(a) and math.isfinite(b) and a < b)]
    if bad:
        raise ValueError(f"calibrate: the bounds of {bad[0]!r} must be finite with lower < upper")
    start = np.array([(x0 or {}).get(k, _child_path(deck, k)[0][-1]) for k in keys], dtype=float)
    outside = [k for k, x, a, b in zip(keys, start, lower, upper, strict=True) if not a <= x <= b]
    if outside:
        raise ValueError(f"calibrate: the start of {outside[0]!r} is outside its bounds")
    late = [t.label for t in targets if t.times.max() > deck.controls.end_time]
    if late:
        raise ValueError(f"calibrate: target {late[0]} has reference times after the run's end, "
                         f"{deck.controls.end_time} ms")
    size = sum(len(t.times) for t in targets)
    task = functools.partial(_variant_residuals, targets=targets, size=size)
    h = step * (upper - lower)
    cache: dict[bytes, np.ndarray] = {}
    runs = [0]

    def fields(x) -> dict:
        return dict(zip(keys, map(float, x), strict=True))

    # the start runs here, so that a target naming a column that does not exist says so at once
    row, first = simulate_variant(deck, fields(start))
    if first is None:
        raise ValueError(f"calibrate: the starting deck does not complete ({row['status']}: {row['message']})")
    cache[start.tobytes()] = target_residuals(first, targets)
    runs[0] += 1

    with Engine(deck, client) as engine:
        def evaluate(points: list[np.ndarray]) -> list[np.ndarray]:
            todo = [(i, fields(p)) for i, p in enumerate(points) if p.tobytes() not in cache]
            runs[0] += len(todo)
            for i, r in engine.map(todo, task).items():
                cache[points[i].tobytes()] = r
            return [cache[p.tobytes()] for p in points]

        def fun(x):
            return evaluate([x])[0]

        def jac(x):
            # central differences; one-sided where a step would leave the bounds
            up = x + h <= upper
            down = x - h >= lower
            unit = np.eye(len(x))
            points = [x] + [x + h[j] * unit[j] for j in range(len(x))] + [x - h[j] * unit[j] for j in range(len(x))]
            f = evaluate(points)
            f0, plus, minus = f[0], f[1:len(x) + 1], f[len(x) + 1:]
            columns = []
            for j in range(len(x)):
                if up[j] and down[j]:
                    columns.append((plus[j] - minus[j]) / (2.0 * h[j]))
                elif up[j]:
                    columns.append((plus[j] - f0) / h[j])
                else:
                    columns.append((f0 - minus[j]) / h[j])
            return np.stack(columns, axis=1)

        fit = least_squares(fun, start, jac=jac, bounds=(lower, upper), max_nfev=max_evaluations,
                            x_scale="jac")
        after = fun(fit.x)
        J = jac(fit.x)
        # the residuals' run-to-run noise: each field moved by a part in 1e9 of its range, far below
        # any physical effect, changes the residuals by what chaotic amplification of rounding makes
        nudged = evaluate([fit.x + np.where(np.arange(len(keys)) == j, NUDGE * (upper[j] - lower[j]), 0.0)
                           for j in range(len(keys))])
        noise = float(np.median([np.sqrt(np.mean((f - after) ** 2) / 2.0) for f in nudged]))
    fitted = deck
    for k, v in fields(fit.x).items():
        fitted = with_field(fitted, k, v)
    _, last = simulate_variant(fitted, {})   # the fitted run itself, for the residual table
    return _report(fitted, keys, start, fit, lower, upper, J, cache[start.tobytes()], after, noise,
                   targets, first, last, runs[0] + 1)


def _report(fitted, keys, start, fit, lower, upper, J, before, after, noise, targets, first, last,
            runs) -> Calibration:
    m, n = J.shape
    span = upper - lower
    scaled = J * span
    singular = np.linalg.svd(scaled, compute_uv=False)
    condition = float(singular[0] / singular[-1]) if singular[-1] > 0 else math.inf
    inverse = np.linalg.pinv(scaled.T @ scaled) * np.outer(span, span)   # (J^T J)^-1 in field units
    s2 = 2.0 * fit.cost / max(m - n, 1)
    error = np.sqrt(np.clip(np.diag(inverse), 0.0, None) * s2)
    resolution = np.sqrt(np.clip(np.diag(inverse), 0.0, None)) * noise
    d = np.sqrt(np.clip(np.diag(inverse), 1e-300, None))
    edges = np.cumsum([0] + [len(t.times) for t in targets])
    labels = [t.label for t in targets]

    def rms(r):
        return [float(np.sqrt(np.mean(r[a:b] ** 2))) for a, b in zip(edges, edges[1:])]

    index = pd.Index(keys, name="field")
    eps = 1e-9 * span
    parameters = pd.DataFrame({
        "start": start, "fitted": fit.x, "lower": lower, "upper": upper, "standard error": error,
        "noise error": resolution, "at bound": (fit.x <= lower + eps) | (fit.x >= upper - eps)}, index=index)
    table = pd.DataFrame({"points": np.diff(edges), "RMS before": rms(before), "RMS after": rms(after)},
                         index=pd.Index(labels, name="target"))
    sensitivity = pd.DataFrame([rms(scaled[:, j]) for j in range(n)], index=index,
                               columns=pd.Index(labels, name="target"))
    correlation = pd.DataFrame(inverse / np.outer(d, d), index=index, columns=keys)
    rows = []
    for t in targets:
        rows.append(pd.DataFrame({
            "target": t.label, "time [ms]": t.times, "reference": t.values,
            "before": t.simulated(first), "after": t.simulated(last) if last is not None else np.nan}))
    return Calibration(deck=fitted, parameters=parameters, targets=table, sensitivity=sensitivity,
                       correlation=correlation, condition=condition, noise=noise,
                       residuals=pd.concat(rows, ignore_index=True), runs=runs, optimizer=fit)
