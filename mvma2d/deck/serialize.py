"""Deck <-> plain data (dicts, lists, numbers, strings), for text formats and saved results.

``to_plain`` drops ``None`` values (TOML has no null) and turns integer dict
keys into strings; ``from_plain`` checks every key and type against the
dataclasses and reports each mistake by its key path.
"""

from __future__ import annotations

import difflib
import functools
import math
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

    Checks types, finite numbers, the fixed length of a list whose default is
    not empty (``length`` in the field's metadata) and the allowed values of a
    name (``choices``); each issue's ``key`` is the key path. Returns the
    object (with defaults where the data were wrong) so that all mistakes are
    found in one pass.
    """
    issues = [] if issues is None else issues
    found: list[tuple[str, str]] = []
    obj = _build(cls, data, path, found)
    issues += [DeckIssue(msg, file, key=key or None) for key, msg in found]
    return obj


def _build(tp, data, path, found):
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return None if data is None else _build(args[0], data, path, found)
    if is_dataclass(tp):
        if not isinstance(data, dict):
            found.append((path, f"expected a table of fields, got {_show(data)}"))
            return tp()
        hints, meta = _fields_of(tp)
        kwargs = {}
        for key, value in data.items():
            where = _join(path, key)
            if key not in hints:
                close = difflib.get_close_matches(key, list(meta), n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                found.append((where, f"unknown field{hint}"))
                continue
            length, choices = meta[key].get("length"), meta[key].get("choices")
            if length is not None and isinstance(value, list) and len(value) != length:
                found.append((where, f"expected {length} values, got {len(value)}"))
                continue
            if choices and isinstance(value, str) and value not in choices:
                found.append((where, f"{value!r}: expected one of {', '.join(choices)}"))
                continue
            kwargs[key] = _build(hints[key], value, where, found)
        return tp(**kwargs)
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(data, list):
            found.append((path, f"expected a list, got {_show(data)}"))
            return []
        return [_build(item, v, f"{path}[{i}]", found) for i, v in enumerate(data)]
    if origin is dict:
        key_t, val_t = typing.get_args(tp)
        if not isinstance(data, dict):
            found.append((path, f"expected a table, got {_show(data)}"))
            return {}
        out = {}
        for k, v in data.items():
            if key_t is int:
                try:
                    k2 = int(k)
                except ValueError:
                    found.append((_join(path, k), "expected a whole-number key"))
                    continue
            else:
                k2 = k
            out[k2] = _build(val_t, v, _join(path, str(k)), found)
        return out
    if tp is float:
        if isinstance(data, bool) or not isinstance(data, (int, float)):
            found.append((path, f"expected a number, got {_show(data)}"))
            return 0.0
        if not math.isfinite(data):
            found.append((path, f"{data}: expected a finite number"))
            return 0.0
        return float(data)
    if tp is int:
        if isinstance(data, bool) or not isinstance(data, (int, float)) or not math.isfinite(data) \
                or data != int(data):
            found.append((path, f"expected a whole number, got {_show(data)}"))
            return 0
        return int(data)
    if tp is str:
        if not isinstance(data, str):
            found.append((path, f"expected text, got {_show(data)}"))
            return ""
        return data
    raise TypeError(f"unsupported field type {tp!r} at {path}")  # a bug in the model, not in input


@functools.cache
def _fields_of(tp):
    """A dataclass's resolved field types and metadata, by name (resolving hints is slow)."""
    return typing.get_type_hints(tp), {f.name: f.metadata for f in fields(tp)}


def _join(path, key):
    return f"{path}.{key}" if path else str(key)


def _show(v):
    s = repr(v)
    return s if len(s) < 40 else s[:37] + "..."
