"""The one place where numba options are set for every kernel."""

import numba
from numba.extending import register_jitable

# no Python objects, no fast-math (the validation tables need IEEE arithmetic),
# no C callback wrapper (no kernel is passed as a first-class function)
_OPTIONS = dict(nogil=True, fastmath=False, error_model="numpy", no_cfunc_wrapper=True)

#: Decorator for kernels, compiled once and cached on disk. They never
#: allocate: they read and fill arrays that their caller owns, so they are
#: compiled without numba's reference counting (``_nrt=False``). With it,
#: every array argument and row view costs atomic increments and decrements,
#: which took half the Runge-Kutta loop's time; a kernel that tries to
#: allocate fails to compile.
jit = numba.njit(**_OPTIONS, cache=True, _nrt=False)

#: Decorator for the few wrappers that allocate scratch arrays for kernels.
jit_allocating = numba.njit(**_OPTIONS, cache=True)

#: Decorator for kernels that only other kernels call and that take long
#: argument lists (the step loop's 40-array callees): no Python entry point,
#: whose wrapper unboxing 40 arrays took seconds to compile.
jit_internal = numba.njit(**_OPTIONS, cache=True, _nrt=False, no_cpython_wrapper=True)

#: Decorator for the submodels' add_/update_ kernels (:mod:`mvma2d.core.submodels`), which take
#: NamedTuples of a dozen arrays: inlined into the right-hand side by numba, since a call passes
#: every array's pointer, shape and strides by value (called, they made the free linkage's step
#: 15 % slower than the hand-written right-hand side they replaced; inlined, it is as fast).
jit_inline = numba.njit(**_OPTIONS, cache=True, _nrt=False, no_cpython_wrapper=True, inline="always")

#: Decorator for small helpers that only kernels call (never Python). A helper
#: is compiled into its callers once for its argument types, with no Python
#: entry point and no cache file of its own. A jitted callee instead compiles a
#: specialization for every literal value a caller passes (kinematics alone
#: asked for 35, one per point number). Called from Python, a helper is the
#: plain Python function. Keep helpers small: the step loop's large callees,
#: made helpers, ran 70 % slower.
_register_helper = register_jitable(**_OPTIONS, _nrt=False)

#: Every helper, so that the first run can count what it compiles.
HELPERS: list = []


def helper(function):
    HELPERS.append(function)
    return _register_helper(function)
