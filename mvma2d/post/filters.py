"""Low-pass filters for crash accelerations: Martin-Graham (Module 12) and SAE J211 CFC.

Both filters are zero-phase, take a record sampled every ``dt`` [s] as a 1-D
array or a 2-D array of channels in columns (filtered along axis 0), and return
a new float64 array of the same shape.

Martin-Graham (slide 12-10, Figure 12-6)
----------------------------------------
The OUTP processor's filter: a symmetric FIR of ``2N + 1`` weights whose gain is
designed to be, with ``fc`` the cut-off and ``ft`` the termination frequency,

* ``H(f) = 1`` for ``|f| <= fc``,
* ``H(f) = (1 + cos(pi (|f| - fc) / (ft - fc))) / 2`` for ``fc < |f| < ft``,
* ``H(f) = 0`` for ``|f| >= ft``.

Its inverse Fourier transform (the ideal kernel, Martin & Graham 1956) is
``h(t) = (sin(2 pi ft t) + sin(2 pi fc t)) / (2 pi t (1 - 4 (ft - fc)^2 t^2))``
with ``h(0) = fc + ft`` and, where ``2 (ft - fc) |t| = 1``,
``h(t) = (pi / 4) sin(pi (fc + ft) t) / (pi t)``.  The weights are
``w_k = dt h(k dt)`` for ``|k| <= N``, divided by their sum so that the DC gain
is exactly 1.  Sampling adds no aliasing while ``ft <= 1 / (2 dt)``; truncation
to ``N`` weights leaves a ripple bounded by ``sum_{|k| > N} |w_k|`` (plus the
renormalisation).  Verified (tests/post/test_filters.py) against the weights
by numerical quadrature of ``H``, and the DFT of the weights against ``H``:
largest ``|G - H|`` 0.0058 for 100/200 Hz, ``N = 201``, ``dt = 0.1 ms``;
3.8e-5 for the same at ``dt = 1 ms``; 0.011 for Example 1's 500/560 Hz at
``dt = 0.1 ms`` (card 1004; at its 1 ms step those frequencies exceed Nyquist).

SAE J211 / ISO 6487 channel frequency classes
---------------------------------------------
J211-1 Appendix C: a two-pole Butterworth section, bilinear with pre-warping at
``2.0775 CFC``, run forward then backward (four poles, zero phase, -3 dB at
``1.667 CFC`` for fine sampling).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

EXTENSIONS = ("polar", "mirror")

#: the standard classes and their nominal -3 dB frequency F_N [Hz] (J211-1 table 1)
CFC_CLASSES = {60: 100.0, 180: 300.0, 600: 1000.0, 1000: 1650.0}
CFC_DESIGN_FACTOR = 2.0775     # single-pass design frequency / CFC (J211-1 Appendix C)
CFC_MIN_RATE = 10.0            # sampling frequency below this x CFC warns


def _record(x) -> np.ndarray:
    arr = np.array(x, dtype=float)      # a copy: the input is never touched
    if arr.ndim not in (1, 2) or arr.shape[0] < 2:
        raise ValueError(f"x: expected a 1-D or 2-D array with at least 2 samples along "
                         f"axis 0, got shape {arr.shape}")
    return arr


def _positive_step(dt) -> float:
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"dt = {dt!r}: the sample interval must be a positive number [s]")
    return float(dt)


def martin_graham_weights(dt, cutoff, termination, n_weights) -> np.ndarray:
    """The ``2N + 1`` normalised Martin-Graham weights, ``w[N + k]`` for ``k = -N..N``.

    Parameters
    ----------
    dt : float
        Sample interval [s].
    cutoff, termination : float
        Cut-off and termination frequencies [Hz], ``0 < cutoff < termination <= 1 / (2 dt)``.
    n_weights : int
        Number ``N >= 1`` of one-sided weights.

    Returns
    -------
    numpy.ndarray
        Symmetric weights summing to 1; see the module docstring for the formula.
    """
    dt = _positive_step(dt)
    nyquist = 0.5 / dt
    if not (np.isfinite(cutoff) and cutoff > 0):
        raise ValueError(f"cutoff = {cutoff!r}: must be a positive frequency [Hz]")
    if not (np.isfinite(termination) and cutoff < termination <= nyquist):
        raise ValueError(f"termination = {termination!r}: must exceed cutoff = {cutoff!r} "
                         f"and not exceed the Nyquist frequency {nyquist:g} Hz")
    try:
        whole = not isinstance(n_weights, bool) and int(n_weights) == n_weights >= 1
    except (TypeError, ValueError, OverflowError):
        whole = False
    if not whole:
        raise ValueError(f"n_weights = {n_weights!r}: must be an integer >= 1")
    k = np.arange(-int(n_weights), int(n_weights) + 1)
    span = (cutoff + termination) * dt
    u = np.abs(2.0 * (termination - cutoff) * dt * k)
    # h(k dt) dt = span sinc(span k) cos(pi u / 2) / (1 - u^2), the roll-off factor
    # rewritten as (pi/2) sinc((1 - u)/2) / (1 + u) so that u = 1 needs no special case
    w = span * np.sinc(span * k) * (0.5 * np.pi) * np.sinc(0.5 * (1.0 - u)) / (1.0 + u)
    return w / w.sum()


def martin_graham(x, dt, cutoff, termination, n_weights, extension="polar") -> np.ndarray:
    """Martin-Graham low-pass filter of a record (OUTP, slide 12-10).

    Parameters
    ----------
    x : array_like
        Samples, 1-D or 2-D (channels in columns; filtered along axis 0).
    dt : float
        Sample interval [s].
    cutoff, termination : float
        Cut-off and termination frequencies [Hz], ``0 < cutoff < termination <= 1 / (2 dt)``.
    n_weights : int
        Number ``N >= 1`` of one-sided weights (``2N + 1`` taps).
    extension : {"polar", "mirror"}
        How each end is extended by ``N`` points so that the output keeps the
        input's length: polar image ``x(-k) = 2 x(0) - x(k)`` (keeps a linear
        trend through the end) or mirror image ``x(-k) = x(k)``; likewise at
        the last sample.  A record shorter than ``N + 1`` is reflected again
        about each new end, as often as needed.

    Returns
    -------
    numpy.ndarray
        The filtered record, same shape as ``x``.
    """
    if extension not in EXTENSIONS:
        raise ValueError(f"extension = {extension!r}: expected 'polar' or 'mirror'")
    w = martin_graham_weights(dt, cutoff, termination, n_weights)
    arr = _record(x)
    n = int(n_weights)
    pad = [(n, n)] + [(0, 0)] * (arr.ndim - 1)
    ext = np.pad(arr, pad, mode="reflect", reflect_type="odd" if extension == "polar" else "even")
    # here, not at import: scipy's signal and ndimage take a second to import
    from scipy import ndimage

    # direct summation (not FFT) so that polynomials the weights preserve come out to rounding
    return ndimage.correlate1d(ext, w, axis=0, mode="constant")[n:n + arr.shape[0]]


def cfc_coefficients(dt, cfc) -> tuple[np.ndarray, np.ndarray]:
    """One pass of the J211-1 Appendix C section as ``(b, a)`` for ``scipy.signal.lfilter``.

    ``wd = 2 pi CFC 2.0775``, ``wa = tan(wd dt / 2)``, ``D = 1 + sqrt(2) wa + wa^2``,
    ``a0 = wa^2 / D``, ``a1 = 2 a0``, ``a2 = a0``, ``b1 = -2 (wa^2 - 1) / D``,
    ``b2 = (-1 + sqrt(2) wa - wa^2) / D``, for
    ``y[i] = a0 x[i] + a1 x[i-1] + a2 x[i-2] + b1 y[i-1] + b2 y[i-2]``;
    returned as ``b = [a0, a1, a2]``, ``a = [1, -b1, -b2]``.

    Parameters
    ----------
    dt : float
        Sample interval [s].
    cfc : int
        Channel frequency class: 60, 180, 600 or 1000.

    Raises
    ------
    ValueError
        For another class, or a sampling frequency ``<= 2 x 2.0775 CFC`` (the
        design frequency at or beyond Nyquist, where ``tan`` no longer maps it).

    Warns
    -----
    UserWarning
        Sampling frequency below ``10 CFC`` (J211's usual guidance; at exactly
        ``10 CFC`` the response still meets the J211 corridor, 10 x F_N would
        reject the common 10 kHz CFC 1000 channel).
    """
    dt = _positive_step(dt)
    if cfc not in CFC_CLASSES:
        raise ValueError(f"cfc = {cfc!r}: expected one of {sorted(CFC_CLASSES)}")
    rate = 1.0 / dt
    if rate <= 2.0 * CFC_DESIGN_FACTOR * cfc:
        raise ValueError(f"dt = {dt!r}: sampling at {rate:g} Hz puts the CFC {cfc} design "
                         f"frequency {CFC_DESIGN_FACTOR * cfc:g} Hz beyond Nyquist")
    if rate < CFC_MIN_RATE * cfc:
        warnings.warn(f"dt = {dt!r}: sampling at {rate:g} Hz is below 10 x CFC {cfc}; "
                      f"the response is distorted near F_N", UserWarning, stacklevel=2)
    wd = 2.0 * math.pi * cfc * CFC_DESIGN_FACTOR
    wa = math.tan(0.5 * wd * dt)
    d = 1.0 + math.sqrt(2.0) * wa + wa * wa
    a0 = wa * wa / d
    b1 = -2.0 * (wa * wa - 1.0) / d
    b2 = (-1.0 + math.sqrt(2.0) * wa - wa * wa) / d
    return np.array([a0, 2.0 * a0, a0]), np.array([1.0, -b1, -b2])


def _pad_length(a) -> int:
    """Points of extension over which the section's slowest pole decays by 1e-8."""
    radius = float(np.max(np.abs(np.roots(a))))
    return max(2, math.ceil(math.log(1e-8) / math.log(radius)))


def cfc_filter(x, dt, cfc) -> np.ndarray:
    """SAE J211-1 / ISO 6487 channel frequency class filter (four-pole, zero phase).

    End handling (J211 asks for the data to be extended, not how): each end is
    extended by ``P`` points of polar image, ``x(-k) = 2 x(0) - x(k)``
    (reflected again about the new end if the record is shorter), ``P`` being
    the number of steps over which the section's slowest pole decays by 1e-8
    (34 for CFC 60 at 1 ms, 333 at 0.1 ms) so that the start-up is forgotten
    before the data begin.  Each pass starts at rest on its first value (the
    steady state of a constant input); the padding is discarded at the end.

    Parameters
    ----------
    x : array_like
        Samples, 1-D or 2-D (channels in columns; filtered along axis 0).
    dt : float
        Sample interval [s].
    cfc : int
        Channel frequency class: 60, 180, 600 or 1000.

    Returns
    -------
    numpy.ndarray
        The filtered record, same shape as ``x``.
    """
    b, a = cfc_coefficients(dt, cfc)
    arr = _record(x)
    n = _pad_length(a)
    pad = [(n, n)] + [(0, 0)] * (arr.ndim - 1)
    y = np.pad(arr, pad, mode="reflect", reflect_type="odd")
    from scipy import signal

    zi = signal.lfilter_zi(b, a).reshape((2,) + (1,) * (arr.ndim - 1))
    for _ in range(2):
        y = signal.lfilter(b, a, y, axis=0, zi=zi * y[0])[0][::-1]
    return y[n:n + arr.shape[0]]
