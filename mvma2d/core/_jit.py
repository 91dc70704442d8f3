"""The one place where numba options are set for every kernel."""

import numba

#: Decorator for all kernels: compiled once and cached on disk, no Python
#: objects, no fast-math (the validation tables need IEEE arithmetic).
jit = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")
