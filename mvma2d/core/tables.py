"""Bisection in sorted tables, shared by the vehicle pulse, material curves and segment motions."""

from mvma2d.core._jit import helper


@helper
def bracket(xs, first, last, x):
    """The row ``lo`` in ``[first, last)`` with ``xs[lo] <= x < xs[lo + 1]``.

    Parameters
    ----------
    xs : ndarray of float64, 1-D (a column of a table may be passed)
        Strictly increasing in rows ``first`` to ``last``.
    first, last : int
        The rows searched; the caller has checked ``xs[first] <= x < xs[last]``.
    x : float
        The value looked up.
    """
    lo = first
    hi = last
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo
