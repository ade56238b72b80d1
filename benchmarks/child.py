"""A measurement in a fresh Python process: its last line of standard output, a JSON object.

The benchmarks that measure peak memory (``ru_maxrss``) or a cold start run the measured code in a
child process of their own script, which prints its figures as one JSON line last
(:mod:`aggregate_scale`, :mod:`parts`).
"""

from __future__ import annotations

import json
import subprocess
import sys


class ChildFailed(RuntimeError):
    """The child process exited with a non-zero status; the message is its standard error."""


def child_measurement(script: str, *arguments: str) -> dict:
    """Run ``python script arguments…`` and return the JSON object of its last output line.

    Raises
    ------
    ChildFailed
        The child exited with a non-zero status (its standard error, stripped, is the message).
    """
    done = subprocess.run([sys.executable, str(script), *map(str, arguments)], capture_output=True, text=True)
    if done.returncode != 0:
        raise ChildFailed(done.stderr.strip())
    return json.loads(done.stdout.strip().splitlines()[-1])
