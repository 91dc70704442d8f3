"""Inertial histories seen from the vehicle: what the tutorial's output tables print.

The vehicle axes are i_v = e(pitch) = (cos, -sin) and k_v = n(pitch) =
(sin, cos) in inertial (x, z) components, with z down.
"""

from __future__ import annotations

import numpy as np

from mvma2d.core import vehicle as cv


def relative_position(vehicle: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Point positions (n, ..., 2) in vehicle coordinates [m]."""
    th = vehicle[:, cv.THETA]
    d = r - np.stack([vehicle[:, cv.X], vehicle[:, cv.Z]], axis=-1).reshape(
        (len(th),) + (1,) * (r.ndim - 2) + (2,))
    c, s = _cs(th, r.ndim)
    return np.stack([d[..., 0] * c - d[..., 1] * s, d[..., 0] * s + d[..., 1] * c], axis=-1)


def relative_velocity(vehicle: np.ndarray, r: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rates of the vehicle coordinates of points (as the vehicle sees them) [m/s]."""
    th = vehicle[:, cv.THETA]
    w = vehicle[:, cv.OMEGA].reshape((len(th),) + (1,) * (r.ndim - 2))
    rel = relative_position(vehicle, r)
    dv = v - np.stack([vehicle[:, cv.VX], vehicle[:, cv.VZ]], axis=-1).reshape(
        (len(th),) + (1,) * (r.ndim - 2) + (2,))
    c, s = _cs(th, r.ndim)
    vx = dv[..., 0] * c - dv[..., 1] * s - w * rel[..., 1]
    vz = dv[..., 0] * s + dv[..., 1] * c + w * rel[..., 0]
    return np.stack([vx, vz], axis=-1)


def components_along_vehicle(vehicle: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Inertial vectors (accelerations, forces) resolved along the vehicle axes."""
    c, s = _cs(vehicle[:, cv.THETA], a.ndim)
    return np.stack([a[..., 0] * c - a[..., 1] * s, a[..., 0] * s + a[..., 1] * c], axis=-1)


def _cs(theta, ndim):
    shape = (len(theta),) + (1,) * (ndim - 2)
    return np.cos(theta).reshape(shape), np.sin(theta).reshape(shape)
