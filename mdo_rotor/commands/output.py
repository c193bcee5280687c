"""The one JSON object a verb prints with ``--json``: strict JSON, SI units."""

from __future__ import annotations

import json

from ..study.output import json_ready


def print_json(report: dict) -> None:
    """Print ``report`` as JSON; a non-finite number (the last iterate of a diverged solve) is
    ``null``, since NaN and Infinity are not JSON and never a result."""
    print(json.dumps(json_ready(report), indent=2))
