"""Package data read by every run, kept in the cache folder in a form that loads fast.

The household knowledge table is 200 KB of YAML: even libyaml's loader took 0.2 s of every
run's start-up to parse it, as long as the judge's whole work on a small house. JSON of the
same data loads in a few milliseconds. So the first run that reads a YAML file writes what it
parsed as JSON into ``cache_dir()/data``, named by the SHA-256 of the file's bytes (an edited
file is parsed afresh, never read stale), and later runs read that. The JSON is written only
when it gives back exactly what YAML gave (``json.loads(json.dumps(data)) == data``: no
non-string keys, dates or NaN); otherwise the YAML is parsed every time. A cache folder that
cannot be written or a copy that does not load costs only the YAML parse.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from tidyscene.paths import cache_dir

#: folder of the cache that holds the parsed data files
FOLDER = "data"


def parse_yaml(raw: bytes) -> Any:
    """``raw`` parsed as safe YAML (libyaml's loader when installed). PyYAML is imported here:
    a run whose data files are all in the cache does not import it."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return yaml.load(raw, Loader=loader)  # noqa: S506 (a safe loader)


def load_yaml(raw: bytes) -> Any:
    """What :func:`parse_yaml` gives for ``raw`` (a data file's bytes), read from the cache
    folder's JSON copy when there is one (module docstring)."""
    path = cache_dir() / FOLDER / f"{hashlib.sha256(raw).hexdigest()}.json"
    try:
        return json.loads(path.read_bytes())
    except (OSError, ValueError):
        pass
    data = parse_yaml(raw)
    try:
        text = json.dumps(data, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError):
        return data
    if json.loads(text) != data:
        return data
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    except OSError:
        pass
    return data


def load_yaml_file(path: str | Path) -> Any:
    """:func:`load_yaml` of a file."""
    return load_yaml(Path(path).read_bytes())
