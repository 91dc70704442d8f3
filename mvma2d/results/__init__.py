"""Results: the Result object and the output categories as pandas tables."""

from mvma2d.results.result import Result, load_result  # noqa: F401
