"""Deck <-> plain data (dicts, lists, numbers, strings), for text formats and saved results.

``to_plain`` drops ``None`` values (TOML has no null) and turns integer dict
keys into strings; ``from_plain`` checks every key and type against the
dataclasses and reports each mistake by its key path.
"""

from __future__ import annotations

import difflib
import types
import typing
from dataclasses import fields, is_dataclass

from mvma2d.errors import DeckIssue


def to_plain(obj):
    """A dataclass tree as dicts and lists of numbers and strings."""
    if is_dataclass(obj):
        out = {}
        for f in fields(obj):
            v = getattr(obj, f.name)
            if v is not None:
                out[f.name] = to_plain(v)
        return out
    if isinstance(obj, dict):
        return {str(k): to_plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_plain(v) for v in obj]
    return obj


def from_plain(cls, data, path: str = "", issues: list[DeckIssue] | None = None, file=None):
    """Build ``cls`` from plain data; append a DeckIssue for every mismatch.

    Returns the object (with defaults where the data were wrong) so that all
    mistakes are found in one pass.
    """
    issues = [] if issues is None else issues
    return _build(cls, data, path, issues, file)


def _build(tp, data, path, issues, file):
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return None if data is None else _build(args[0], data, path, issues, file)
    if is_dataclass(tp):
        if not isinstance(data, dict):
            issues.append(DeckIssue(f"{path or 'deck'}: expected a table of fields, got {_show(data)}", file))
            return tp()
        hints = typing.get_type_hints(tp)
        names = [f.name for f in fields(tp)]
        kwargs = {}
        for key, value in data.items():
            if key not in hints:
                close = difflib.get_close_matches(key, names, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                issues.append(DeckIssue(f"{_join(path, key)}: unknown field{hint}", file))
                continue
            kwargs[key] = _build(hints[key], value, _join(path, key), issues, file)
        return tp(**kwargs)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(data, list):
            issues.append(DeckIssue(f"{path}: expected a list, got {_show(data)}", file))
            return []
        return [_build(item, v, f"{path}[{i}]", issues, file) for i, v in enumerate(data)]
    if origin is dict:
        key_t, val_t = typing.get_args(tp)
        if not isinstance(data, dict):
            issues.append(DeckIssue(f"{path}: expected a table, got {_show(data)}", file))
            return {}
        out = {}
        for k, v in data.items():
            if key_t is int:
                try:
                    k2 = int(k)
                except ValueError:
                    issues.append(DeckIssue(f"{_join(path, k)}: expected a whole-number key", file))
                    continue
            else:
                k2 = k
            out[k2] = _build(val_t, v, _join(path, str(k)), issues, file)
        return out
    if tp is float:
        if isinstance(data, bool) or not isinstance(data, (int, float)):
            issues.append(DeckIssue(f"{path}: expected a number, got {_show(data)}", file))
            return 0.0
        return float(data)
    if tp is int:
        if isinstance(data, bool) or not isinstance(data, (int, float)) or data != int(data):
            issues.append(DeckIssue(f"{path}: expected a whole number, got {_show(data)}", file))
            return 0
        return int(data)
    if tp is str:
        if not isinstance(data, str):
            issues.append(DeckIssue(f"{path}: expected text, got {_show(data)}", file))
            return ""
        return data
    raise TypeError(f"unsupported field type {tp!r} at {path}")  # a bug in the model, not in input


def _join(path, key):
    return f"{path}.{key}" if path else str(key)


def _show(v):
    s = repr(v)
    return s if len(s) < 40 else s[:37] + "..."
