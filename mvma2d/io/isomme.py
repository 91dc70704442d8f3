"""ISO-MME (ISO/TS 13499) folders: the exchange format of crash-test data, written and read.

A test is a folder ``<test>/`` holding the header ``<test>.mme`` (the test and its test objects,
``Name :value`` lines), and ``Channel/``: the channel list ``<test>.chn`` and one file per
channel, ``<test>.001``, ``<test>.002``... Each channel file is a header of ``Name :value`` lines
(its 16-character channel code, unit, time of the first sample and sampling interval: the time
axis is implicit) followed by one value per line. Values not known are written ``NOVALUE``, as
the standard has it.

The channel code is test object (1), position (1), main location (4), fine locations 1-3 (2
each), physical dimension (2), direction (1) and filter class (1): ``11HEAD0000H3ACXA`` is the
head of the occupant of vehicle 1's front left seat, a Hybrid III, acceleration along X, CFC
1000. :func:`channel_code` builds one and checks the field widths.
"""

from __future__ import annotations

import math
import re
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

NOVALUE = "NOVALUE"
EDITION = "1.6"
_LINE = re.compile(r"([^:]*[^:\s])\s*:(.*)")
#: the field widths of a channel code, in order
CODE_FIELDS = (("test object", 1), ("position", 1), ("main location", 4), ("fine location 1", 2),
               ("fine location 2", 2), ("fine location 3", 2), ("physical dimension", 2), ("direction", 1),
               ("filter class", 1))


def channel_code(**parts: str) -> str:
    """A channel code from its fields (keyword names as :data:`CODE_FIELDS`, spaces as
    underscores); each must have its field's width of upper-case letters and digits."""
    code = ""
    for name, width in CODE_FIELDS:
        value = str(parts.pop(name.replace(" ", "_")))
        if len(value) != width or not re.fullmatch(r"[A-Z0-9?]+", value):
            raise ValueError(f"channel code field {name!r}: {value!r} is not {width} upper-case letters or digits")
        code += value
    if parts:
        raise TypeError(f"unknown channel code fields {sorted(parts)}")
    return code


@dataclass
class Channel:
    """One channel: its code, a name in words, its unit (SI, as written in the file), the time of
    its first sample and its sampling interval [s], its values, and any further header lines."""

    code: str
    name: str
    unit: str
    first_time: float
    interval: float
    values: np.ndarray
    header: dict = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        """The sample times [s]."""
        return self.first_time + self.interval * np.arange(len(self.values))


def _lines(entries) -> str:
    """``Name :value`` lines, the names padded to the column the standard's examples use."""
    return "".join(f"{name:<28s}:{NOVALUE if value is None else value}\n" for name, value in entries)


def _number(value: float) -> str:
    return NOVALUE if value is None or not math.isfinite(value) else f"{value:.9g}"


def write_isomme(folder, test: str, header: list[tuple[str, object]], channels: list[Channel]) -> Path:
    """Write the ISO-MME folder ``folder/test`` (refused if it exists); returns its path.

    Parameters
    ----------
    folder : path
        Where the test's folder is made.
    test : str
        The test's name: the folder's and the files' (letters, digits, ``-`` and ``_``).
    header : list of (name, value)
        The ``.mme`` lines after the edition number, in order (None writes NOVALUE).
    channels : list of Channel
    """
    if not re.fullmatch(r"[A-Za-z0-9_-]+", test):
        raise ValueError(f"test name {test!r}: letters, digits, '-' and '_' only")
    codes = [c.code for c in channels]
    if len(set(codes)) != len(codes):
        raise ValueError(f"channel codes repeat: {sorted({c for c in codes if codes.count(c) > 1})}")
    root = Path(folder) / test
    root.mkdir(parents=True, exist_ok=False)
    (root / "Channel").mkdir()
    (root / f"{test}.mme").write_text(_lines([("Data format edition number", EDITION), *header]), encoding="utf-8")
    listing = [("Instrumentation standard", "ISO 6487"), ("Number of channels", len(channels))]
    for k, c in enumerate(channels, start=1):
        listing.append((f"Name of channel {k:03d}", f"{c.code} / {c.name}"))
        entries = [("Instrumentation standard", "ISO 6487"), ("Data source", "mvma2d simulation"),
                   ("Name of the channel", c.name), ("Channel code", c.code), *c.header.items(),
                   ("Unit", c.unit), ("Reference channel", "implicit"),
                   ("Time of first sample", _number(c.first_time)), ("Sampling interval", _number(c.interval)),
                   ("Number of samples", len(c.values))]
        data = "".join(f"{_number(float(v))}\n" for v in c.values)
        (root / "Channel" / f"{test}.{k:03d}").write_text(_lines(entries) + data, encoding="utf-8")
    (root / "Channel" / f"{test}.chn").write_text(_lines(listing), encoding="utf-8")
    return root


def read_header(text: str) -> dict[str, str]:
    """The ``Name :value`` lines of an ISO-MME header file (values as text, stripped)."""
    out = {}
    for line in text.splitlines():
        match = _LINE.fullmatch(line.strip())
        if match:
            out[match.group(1)] = match.group(2).strip()
    return out


def read_isomme(root) -> tuple[dict[str, str], list[Channel]]:
    """The ``.mme`` header and every channel of an ISO-MME test: its folder (the one holding the
    ``.mme`` file, or a folder with one such test inside) or a zip archive of it."""
    root = Path(root)
    if root.is_file() and zipfile.is_zipfile(root):
        with tempfile.TemporaryDirectory() as scratch, zipfile.ZipFile(root) as archive:
            archive.extractall(scratch)
            return read_isomme(scratch)
    found = sorted(root.glob("*.mme")) or sorted(root.glob("*/*.mme"))
    if len(found) != 1:
        raise ValueError(f"{root}: expected one .mme header, found {len(found)}")
    mme = found[0]
    header = read_header(mme.read_text(encoding="utf-8", errors="replace"))
    channels = []
    for path in sorted((mme.parent / "Channel").glob(f"{mme.stem}.[0-9][0-9][0-9]")):
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
        head: dict[str, str] = {}
        start = len(lines)
        for k, line in enumerate(lines):
            match = _LINE.fullmatch(line.strip())
            if match is None and line.strip():
                start = k
                break
            if match:
                head[match.group(1)] = match.group(2).strip()
        try:
            values = np.array([np.nan if v.strip() == NOVALUE else float(v) for v in lines[start:] if v.strip()])
            first = float(head.get("Time of first sample", "0") or 0)
            interval = float(head["Sampling interval"])
        except (KeyError, ValueError) as exc:
            raise ValueError(f"{path}: not an ISO-MME channel file with an implicit time axis ({exc})") from None
        if "Channel code" not in head:
            raise ValueError(f"{path}: no 'Channel code' line")
        known = {"Channel code", "Name of the channel", "Unit", "Time of first sample", "Sampling interval"}
        channels.append(Channel(head["Channel code"], head.get("Name of the channel", ""), head.get("Unit", ""),
                                first, interval, values, {k: v for k, v in head.items() if k not in known}))
    return header, channels
