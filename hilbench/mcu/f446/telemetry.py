"""f446: telemetry from the firmware's own console lines; the parser is the one a rig's board
console uses too (hilbench/io/console_lines.py)."""

from __future__ import annotations

from hilbench.io.console_lines import LineBuffer, TelemetryParser

__all__ = ["LineBuffer", "TelemetryParser"]
