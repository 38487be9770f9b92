"""Record layer: recorders (in memory; rerun .rrd), run metadata, exports."""

from hilbench.record.base import (
    MCU_COLUMNS,
    PLANT_COLUMNS,
    BlockBuffer,
    Event,
    EventKind,
    McuRow,
    MemoryRecorder,
    PlantRow,
    Recorder,
    RunInfo,
    write_csv,
)

__all__ = ["MCU_COLUMNS", "PLANT_COLUMNS", "BlockBuffer", "Event", "EventKind", "McuRow", "MemoryRecorder", "PlantRow", "Recorder", "RunInfo",
           "write_csv"]
