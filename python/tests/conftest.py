"""Shared test settings: headless matplotlib."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")
