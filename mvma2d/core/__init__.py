"""Numba kernels: plain float arrays in SI units in, preallocated arrays out.

Nothing here imports the deck model, pandas, matplotlib or ipywidgets; the
import-linter contract in pyproject.toml enforces it.
"""

import hashlib
from pathlib import Path


def _drop_stale_cache() -> None:
    """Delete numba's cached kernels when any core source changed since they were compiled.

    numba checks only the timestamp of the file that defines a kernel, but the
    kernels bake in constants from the other modules (layout.py above all), so
    editing one of those would otherwise leave wrong machine code in the cache.
    """
    here = Path(__file__).parent
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in sorted(here.glob("*.py")))).hexdigest()
    cache = here / "__pycache__"
    stamp = cache / "mvma2d-core-sources.sha256"
    try:
        if stamp.exists() and stamp.read_text() == digest:
            return
        for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
            f.unlink()
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # a read-only installation: its files do not change
        pass


_drop_stale_cache()


def kernel_names() -> set[str]:
    """The qualified names of every compiled function of the core: its kernels and their helpers."""
    import importlib
    import pkgutil

    import numba

    from mvma2d.core import _jit

    names = set()
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        for obj in vars(module).values():
            if isinstance(obj, numba.core.dispatcher.Dispatcher) and obj.py_func.__module__ == module.__name__:
                names.add(f"{module.__name__}.{obj.py_func.__qualname__}")
    names.update(f"{f.__module__}.{f.__qualname__}" for f in _jit.HELPERS)
    return names
