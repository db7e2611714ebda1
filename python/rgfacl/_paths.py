"""What a config argument names on disk, shared by ``rgfacl.play``, ``rgfacl.train`` and
``rgfacl.sweep`` (its own module, so that those import it rather than each other)."""

from __future__ import annotations

import os


def _toml_path(config: object) -> str | None:
    """The file a config argument names: an ``os.PathLike``, or a one-line ``str`` ending in
    ``.toml`` (no TOML text looks like that); ``None`` for anything else."""
    if isinstance(config, os.PathLike):
        return os.fspath(config)
    if isinstance(config, str) and "\n" not in config and config.strip().endswith(".toml"):
        return config.strip()
    return None
