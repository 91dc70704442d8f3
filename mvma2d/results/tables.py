"""A result's tables as files: plain CSV that any reader takes, described by one Frictionless
Data Package (``datapackage.json``) beside them.

Each CSV is one header row of column names (units in brackets, as in :meth:`Result.table`) and
one row per record, nothing else, so ``pandas.read_csv(path)`` reads it back to the same names
and values (numbers to ten significant digits). Everything a comment line used to say (the
run's titles, the category, the units, the sampling) is in ``datapackage.json``
(https://specs.frictionlessdata.io/data-package/): one resource per file, with its category,
title, rows, sampling and a schema of typed fields with their units. :func:`read_csv` reads a
file and attaches its resource's description as ``DataFrame.attrs``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pandas as pd

from mvma2d.results import categories
from mvma2d.results.format import display_system, title_lines

DATAPACKAGE = "datapackage.json"
FLOAT_FORMAT = "%.10g"
_UNIT = re.compile(r"\[([^\[\]]+)\]\s*$")


def field_schema(table: pd.DataFrame) -> list[dict]:
    """Frictionless field descriptors: name, type, and the unit the name carries in brackets."""
    fields = []
    for name, column in table.items():
        kind = ("integer" if pd.api.types.is_integer_dtype(column) else
                "number" if pd.api.types.is_numeric_dtype(column) else
                "boolean" if pd.api.types.is_bool_dtype(column) else "string")
        described = {"name": str(name), "type": kind}
        unit = _UNIT.search(str(name))
        if unit:
            described["unit"] = unit.group(1)
        fields.append(described)
    return fields


def write_tables(result, folder, *, units: str | None = None, categories_wanted=None) -> list[Path]:
    """Write every available category (of ``categories_wanted``, if given), the belt pages (with
    category 4) and the energy account as plain CSV into ``folder``, and ``datapackage.json``
    describing them; returns the paths (the package last)."""
    from mvma2d.results.belts import CSV_NAME as BELTS_CSV

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    system = display_system(result.deck, units)
    step_ms = float(result.deck.controls.integration_step)
    sampling = {"integration step [ms]": step_ms, "output step [ms]": step_ms * result.output_every}
    tables = [(f"{categories.slug(n)}.csv", n, f"category {n}: {categories.TITLES[n]}",
               lambda n=n: result.table(n, units=units)) for n in result.categories
              if categories_wanted is None or n in categories_wanted]
    if result.model.belts.active and 4 in result.categories and (categories_wanted is None or 4 in categories_wanted):
        tables.append((BELTS_CSV, 4, f"category 4: {categories.TITLES[4]}: the belt pages",
                       lambda: result.belts(units=units)))
    tables.append(("energy_account.csv", None, "energy account", lambda: result.energy(units=units)))
    resources, written = [], []
    for name, category, title, make in tables:
        table = make()
        path = folder / name
        table.to_csv(path, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
        written.append(path)
        resources.append({
            "name": Path(name).stem.lstrip("0123456789_").replace("_", "-") or Path(name).stem,
            "path": name, "title": title, "category": category, "format": "csv", "mediatype": "text/csv",
            "encoding": "utf-8", "rows": len(table),
            "sampling": "every output step",
            "schema": {"fields": field_schema(table)}})
    lines = title_lines(result.deck)
    package = {
        "profile": "tabular-data-package",
        "name": "mvma2d-results",
        "title": lines[0] if lines else "",
        "description": " ".join(lines[1:]),
        "mvma2d": {"units": system, "completed": result.completed, "message": result.message,
                   "end time [ms]": float(result.time[-1] * 1e3) if len(result.time) else None, **sampling},
        "resources": resources,
    }
    path = folder / DATAPACKAGE
    path.write_text(json.dumps(package, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    written.append(path)
    return written


def read_csv(path) -> pd.DataFrame:
    """A table written by ``Result.to_csv`` or ``mvma2d run``: the same names and values, string
    columns kept as written (an empty cell stays an empty string), and in ``attrs`` what the
    folder's ``datapackage.json`` says of it (title, category, sampling, units by column)."""
    path = Path(path)
    package = path.parent / DATAPACKAGE
    resource = None
    if package.exists():
        described = json.loads(package.read_text(encoding="utf-8"))
        resource = next((r for r in described.get("resources", []) if r.get("path") == path.name), None)
    strings = []
    if resource is not None:
        strings = [f["name"] for f in resource["schema"]["fields"] if f["type"] == "string"]
    table = pd.read_csv(path, dtype={name: str for name in strings}, keep_default_na=False,
                        na_values={c: ["", "NaN", "nan"] for c in _numeric(path, strings)})
    if resource is not None:
        table.attrs.update(title=resource["title"], category=resource["category"], sampling=resource["sampling"],
                           units={f["name"]: f["unit"] for f in resource["schema"]["fields"] if "unit" in f})
    return table


def _numeric(path: Path, strings: list[str]) -> list[str]:
    header = pd.read_csv(path, nrows=0).columns
    return [c for c in header if c not in strings]
