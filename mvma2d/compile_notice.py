"""The first run's compile, said aloud: numba compiles the kernels once per machine.

A first ``mvma2d run`` spends about a minute compiling before it simulates
anything; later runs load the kernels from numba's cache in about a second.
:func:`compile_notice` listens to numba's compile events: at the first one it
says what is happening and how long it takes, then counts the kernels as they
are compiled. A run served from the cache raises no compile event and prints
nothing.
"""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from typing import TextIO

from numba.core import event

#: measured by validation/performance.py on the project's 2-core machine (empty cache)
EXPECTED = "about a minute on a 2-core machine"


class _Listener(event.Listener):
    def __init__(self, stream: TextIO, total: int):
        self.stream, self.total = stream, total
        self.done: set[str] = set()
        self.started: float | None = None
        self.bar = None

    def on_start(self, ev):
        if self.started is not None:
            return
        self.started = time.perf_counter()
        print(f"compiling mvma2d's kernels for this machine, once ({EXPECTED}); later runs load them "
              "from numba's cache", file=self.stream, flush=True)
        if self.stream.isatty():
            from tqdm.auto import tqdm

            self.bar = tqdm(total=self.total, desc="compiling", unit=" kernels", leave=False, file=self.stream)

    def on_end(self, ev):
        dispatcher = ev.data.get("dispatcher")
        function = getattr(dispatcher, "py_func", None)
        if function is None or not function.__module__.startswith("mvma2d.core."):
            return
        name = f"{function.__module__}.{function.__qualname__}"
        if name in self.done:
            return
        self.done.add(name)
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_postfix_str(name.removeprefix("mvma2d.core."), refresh=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()
        if self.started is not None:
            print(f"compiled {len(self.done)} kernels in {time.perf_counter() - self.started:.0f} s",
                  file=self.stream, flush=True)


@contextmanager
def compile_notice(stream: TextIO | None = None):
    """Within this block, tell ``stream`` (standard error) when and how far numba compiles mvma2d's kernels."""
    from mvma2d.core import kernel_names

    listener = _Listener(stream if stream is not None else sys.stderr, len(kernel_names()))
    event.register("numba:compile", listener)
    try:
        yield listener
    finally:
        event.unregister("numba:compile", listener)
        listener.close()
