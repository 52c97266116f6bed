"""Files that are either complete or not there: every file the project writes
(gaits, neuron values, summaries, parameter files, bag metadata) goes through
`atomic_write_text`. No ROS here."""
from __future__ import annotations

import os
import tempfile


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write to a temporary file beside `path`, fsync it, rename it over
    `path`: a reader (or a crash) never sees a half-written file."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def replace_section(path: str | os.PathLike, begin: str, end: str, text: str,
                    default: str = "# Benchmarks\n") -> None:
    """Put `text` (which starts with `begin` and ends with `end`) in place of
    the part of the file between those markers, or append it; atomically.
    The benchmark and documentation scripts each own one such section."""
    import re
    doc = open(path, encoding="utf-8").read() if os.path.exists(path) else default
    if begin in doc and end in doc:
        doc = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: text, doc, flags=re.S)
    else:
        doc = doc.rstrip("\n") + "\n\n" + text + "\n"
    atomic_write_text(path, doc)
