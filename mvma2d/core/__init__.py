"""Numba kernels: plain float arrays in SI units in, preallocated arrays out.

Nothing here imports the deck model, pandas, matplotlib or ipywidgets; the
import-linter contract in pyproject.toml enforces it.
"""
