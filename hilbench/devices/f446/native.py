"""f446: build and load the C block hook (native/f446hooks.c) against the unicorn wheel's library.

Built on first use into the build cache (`build/f446hooks/<source hash>/`, git-ignored), like
the firmware's host library; the wheel ships unicorn's headers and libunicorn.so.2, so nothing
of unicorn is vendored. The C side holds the exception model's state; Python reads and writes
it through `HookState` and calls `hb_refresh` after a change.
"""

from __future__ import annotations

import ctypes
import hashlib
import shutil
from pathlib import Path

from hilbench.core.errors import FirmwareError

SOURCE = Path(__file__).with_name("native") / "f446hooks.c"
CACHE_SLOTS = 16384
NUM_EXC = 160


class BlockInfo(ctypes.Structure):
    _fields_ = [("addr", ctypes.c_uint32), ("size", ctypes.c_uint16), ("count", ctypes.c_uint16),
                ("fp_at", ctypes.c_int16), ("cost", ctypes.c_uint16), ("wfi", ctypes.c_uint8),
                ("n_div", ctypes.c_uint8), ("refill", ctypes.c_uint8), ("lines", ctypes.c_uint8)]


class BlockDivs(ctypes.Structure):
    _fields_ = [("div_at", ctypes.c_int16 * 8), ("div_rd", ctypes.c_uint8 * 8)]


LOOP_SLOTS, LOOP_WORDS = 2048, 17 + 33


class LoopInfo(ctypes.Structure):
    _fields_ = [("addr", ctypes.c_uint32), ("verifying", ctypes.c_uint32), ("checked", ctypes.c_uint32),
                ("cached_at", ctypes.c_uint32), ("last_visit", ctypes.c_uint64),
                ("period", ctypes.c_uint64), ("since", ctypes.c_uint64), ("changes_at", ctypes.c_uint64),
                ("fp_at_visit", ctypes.c_uint64), ("known", ctypes.c_uint32), ("known_period", ctypes.c_uint32),
                ("armed", ctypes.c_uint32), ("speculative", ctypes.c_uint32), ("spec_pad", ctypes.c_uint32),
                ("regs", ctypes.c_uint32 * LOOP_WORDS)]


class HookState(ctypes.Structure):
    """hb_state of f446hooks.c."""

    _fields_ = [("cycles", ctypes.c_uint64), ("deadline", ctypes.c_uint64), ("stop", ctypes.c_int32),
                ("last_wfi", ctypes.c_int32), ("fp_off", ctypes.c_int32), ("fault_pc", ctypes.c_uint32),
                ("blocks", ctypes.c_uint64),
                ("enabled", ctypes.c_uint32 * 4), ("pending", ctypes.c_uint32 * 5), ("levels", ctypes.c_uint32 * 4),
                ("priority", ctypes.c_uint8 * NUM_EXC), ("active", ctypes.c_int32 * 64), ("n_active", ctypes.c_int32),
                ("prigroup", ctypes.c_int32), ("vtor", ctypes.c_uint32), ("scr", ctypes.c_uint32),
                ("fpccr", ctypes.c_uint32), ("fpcar", ctypes.c_uint32), ("msp_floor", ctypes.c_uint32),
                ("sram_lo", ctypes.c_uint32), ("sram_hi", ctypes.c_uint32), ("fault", ctypes.c_int32),
                ("fault_info", ctypes.c_uint32 * 4), ("best_n", ctypes.c_int32), ("best_group", ctypes.c_int32),
                ("active_prio", ctypes.c_int32), ("waiting", ctypes.c_int32), ("entries", ctypes.c_uint32 * NUM_EXC),
                ("tail_chains", ctypes.c_uint64), ("raise_at", ctypes.c_uint64 * 8), ("raise_irq", ctypes.c_int32 * 8),
                ("raise_period", ctypes.c_uint64 * 8),
                ("raise_next", ctypes.c_uint64), ("sleeps_in_hook", ctypes.c_uint64),
                ("prev_block", ctypes.c_uint32), ("changes", ctypes.c_uint64), ("n_verifying", ctypes.c_int32),
                ("ff_loops", ctypes.c_uint64), ("ff_cycles", ctypes.c_uint64), ("sram", ctypes.c_void_p),
                ("sram_copy", ctypes.c_void_p), ("sram_size", ctypes.c_uint32), ("wires", ctypes.c_void_p),
                ("flash", ctypes.c_void_p), ("flash_size", ctypes.c_uint32), ("flash_pad", ctypes.c_uint32),
                # cycle timing: the running block (CYCCNT mid-block), the flash interface (FLASH_ACR)
                ("next_seq", ctypes.c_uint32), ("blk_addr", ctypes.c_uint32), ("blk_size", ctypes.c_uint32),
                ("blk_valid", ctypes.c_int32), ("blk_start", ctypes.c_uint64), ("blk_dyn", ctypes.c_uint64),
                ("div_pending", ctypes.c_int32), ("n_div", ctypes.c_int32), ("div_at", ctypes.c_int16 * 8),
                ("div_rd", ctypes.c_uint8 * 8), ("div_pad", ctypes.c_uint32), ("div_cycles_total", ctypes.c_uint64),
                ("flash_ws", ctypes.c_uint32), ("acr_prften", ctypes.c_uint32), ("acr_icen", ctypes.c_uint32),
                ("acr_dcen", ctypes.c_uint32), ("fetch_line", ctypes.c_uint32),
                ("icache", (ctypes.c_uint32 * 4) * 16), ("dcache", ctypes.c_uint32 * 8),
                ("fetch_stall_cycles", ctypes.c_uint64), ("data_stall_cycles", ctypes.c_uint64),
                ("refills", ctypes.c_uint64), ("icache_misses", ctypes.c_uint64), ("dcache_misses", ctypes.c_uint64),
                ("blk_first_line", ctypes.c_uint32), ("blk_lines", ctypes.c_uint32), ("blk_fetch", ctypes.c_uint32),
                ("fetch_pad", ctypes.c_uint32), ("fetch_cum", ctypes.c_uint16 * 64),
                ("idle_at", ctypes.c_uint64),
                ("n_loops", ctypes.c_uint32), ("verify_slot", ctypes.c_int32), ("verify_until", ctypes.c_uint64),
                ("no_skip", ctypes.c_int32), ("loops_pad", ctypes.c_uint32), ("loop_clears", ctypes.c_uint64),
                ("ff_misses", ctypes.c_uint64 * 4), ("div0_trap", ctypes.c_int32), ("div0_hooked", ctypes.c_int32),
                ("resume_inside", ctypes.c_int32), ("resume_pad", ctypes.c_int32),
                ("ppb_read", ctypes.c_void_p), ("ppb_write", ctypes.c_void_p), ("ppb_fast", ctypes.c_int32),
                ("ppb_pad", ctypes.c_uint32), ("ppb_fast_accesses", ctypes.c_uint64),
                ("verify_next_seq", ctypes.c_uint32), ("verify_fetch_line", ctypes.c_uint32),
                ("verify_icache", (ctypes.c_uint32 * 4) * 16), ("verify_dcache", ctypes.c_uint32 * 8),
                ("periph_reads", ctypes.c_uint64), ("verify_periph_reads", ctypes.c_uint64),
                ("loops", LoopInfo * LOOP_SLOTS), ("cache", BlockInfo * CACHE_SLOTS),
                ("cache_divs", BlockDivs * CACHE_SLOTS)]


FT_SLOTS, QW_RING, RC_SLOTS, RC_STAGES = 2, 8192, 4, 4
US_SLOTS, US_RING = 3, 1024


class Usart(ctypes.Structure):
    """hb_usart of f446hooks.c: a USART's SR/DR path while the Python model has handed it over."""

    _fields_ = [("handed", ctypes.c_uint32), ("base", ctypes.c_uint32), ("irq", ctypes.c_int32),
                ("sr", ctypes.c_uint32), ("cr1", ctypes.c_uint32), ("rx_data", ctypes.c_uint32),
                ("sr_read", ctypes.c_uint32), ("data_mask", ctypes.c_uint32), ("shifting", ctypes.c_int32),
                ("holding", ctypes.c_int32), ("has_raise", ctypes.c_uint32), ("pad", ctypes.c_uint32),
                ("brr", ctypes.c_uint32), ("cr2", ctypes.c_uint32), ("cr3", ctypes.c_uint32), ("gtpr", ctypes.c_uint32),
                ("shift_end", ctypes.c_uint64), ("char_cycles", ctypes.c_uint64), ("raise_at", ctypes.c_uint64),
                ("idle_at", ctypes.c_uint64), ("overwrites", ctypes.c_uint64), ("overwrite_pc", ctypes.c_uint32),
                ("overwrite_pad", ctypes.c_uint32),
                ("tx_bytes", ctypes.c_uint64), ("rx_lost", ctypes.c_uint64), ("rx_head", ctypes.c_uint64),
                ("rx_tail", ctypes.c_uint64), ("tx_head", ctypes.c_uint64), ("tx_tail", ctypes.c_uint64),
                ("rx_at", ctypes.c_uint64 * US_RING), ("tx_at", ctypes.c_uint64 * US_RING),
                ("rx_byte", ctypes.c_uint32 * US_RING), ("tx_byte", ctypes.c_uint32 * US_RING)]


class Wires(ctypes.Structure):
    """hb_wires of f446hooks.c: the fast timers and the quadrature output handled in C."""

    _fields_ = [("py_read", ctypes.c_void_p), ("py_write", ctypes.c_void_p), ("raise_ft", ctypes.c_int32 * 8),
                ("ft_sr", ctypes.c_uint32 * FT_SLOTS), ("ft_irq", ctypes.c_int32 * FT_SLOTS),
                ("ft_uif", ctypes.c_uint32 * FT_SLOTS), ("ft_uie", ctypes.c_uint32 * FT_SLOTS),
                ("ft_pad", ctypes.c_uint32), ("ft_updates", ctypes.c_uint64 * FT_SLOTS),
                ("ft_cnt", ctypes.c_uint32 * FT_SLOTS), ("ft_cnt0", ctypes.c_uint32 * FT_SLOTS),
                ("ft_c0", ctypes.c_uint64 * FT_SLOTS), ("ft_num", ctypes.c_uint64 * FT_SLOTS),
                ("ft_den", ctypes.c_uint64 * FT_SLOTS), ("ft_div", ctypes.c_uint64 * FT_SLOTS),
                ("ft_mod", ctypes.c_uint64 * FT_SLOTS),
                ("fast_writes", ctypes.c_uint64), ("qw_bsrr", ctypes.c_uint32), ("qw_a", ctypes.c_uint32),
                ("qw_b", ctypes.c_uint32), ("qw_odr", ctypes.c_uint32), ("qw_enabled", ctypes.c_int32),
                ("qw_pad", ctypes.c_int32), ("qw_edges", ctypes.c_int64), ("qw_glitches", ctypes.c_uint64),
                ("qw_n", ctypes.c_uint64), ("rc_addr", ctypes.c_uint32 * RC_SLOTS),
                ("rc_seen", ctypes.c_uint32 * RC_SLOTS), ("rc_gen", ctypes.c_uint64 * RC_SLOTS),
                ("rc_value", (ctypes.c_uint32 * RC_STAGES) * RC_SLOTS),
                ("rc_until", (ctypes.c_uint64 * RC_STAGES) * RC_SLOTS), ("gen", ctypes.c_uint64), ("cached_reads", ctypes.c_uint64),
                ("ram_live_end", ctypes.c_uint32), ("rc_pad", ctypes.c_uint32), ("fp_blocks", ctypes.c_uint64), ("qw_at", ctypes.c_uint64 * QW_RING),
                ("qw_count", ctypes.c_int64 * QW_RING), ("us_tx_pending", ctypes.c_uint64),
                ("us_tx_full", ctypes.c_uint64),
                ("us", Usart * US_SLOTS), ("heap_end_var", ctypes.c_uint32), ("heap_pad", ctypes.c_uint32)]


def _unicorn_dirs() -> tuple[Path, Path]:
    import unicorn
    root = Path(unicorn.__file__).parent
    return root / "include", root / "lib"


def build_root() -> Path:
    """The checkout's build/f446hooks, or the user cache's for an installed wheel (hilbench/core/paths.py)."""
    from hilbench.core.paths import build_dir
    return build_dir("f446hooks")


def library_path(source: Path = SOURCE) -> Path:
    """Build the hook library (or another C source of native/ against unicorn) if needed; its path."""
    include, lib = _unicorn_dirs()
    if not (include / "unicorn" / "unicorn.h").is_file() or not (lib / "libunicorn.so.2").is_file():
        raise FirmwareError(f"{include.parent}: the unicorn wheel has no C headers or libunicorn.so.2")
    digest = hashlib.sha256(source.read_bytes() + str(lib).encode()).hexdigest()[:16]
    out_dir = build_root() / digest
    out = out_dir / f"lib{source.stem}.so"
    if out.is_file():
        return out
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        raise FirmwareError("cc: no C compiler on PATH for the f446 block hook")
    from hilbench.core.build_cache import build_locked

    staging = Path(str(out) + ".tmp")
    command = [cc, "-O2", "-shared", "-fPIC", "-Wall", "-Wextra", "-Werror", f"-I{include}", str(source),
               "-o", str(staging), f"-L{lib}", "-l:libunicorn.so.2", f"-Wl,-rpath,{lib}"]
    build_locked(out_dir, command, f"{source}: building the f446 block hook", product=out, staging=staging,
                 timeout_s=120)
    return out


_lib: ctypes.CDLL | None = None
_unicorn: ctypes.CDLL | None = None

# uc_cb_mmio_read_t / uc_cb_mmio_write_t of unicorn.h
MMIO_READ = ctypes.CFUNCTYPE(ctypes.c_uint64, ctypes.c_void_p, ctypes.c_uint64, ctypes.c_uint, ctypes.c_void_p)
MMIO_WRITE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_uint64, ctypes.c_uint, ctypes.c_uint64, ctypes.c_void_p)


def unicorn_library() -> ctypes.CDLL:
    """libunicorn.so.2 of the wheel (the one the Python binding loaded) for its C API."""
    global _unicorn
    if _unicorn is None:
        lib = ctypes.CDLL(str(_unicorn_dirs()[1] / "libunicorn.so.2"))
        lib.uc_mmio_map.argtypes = [ctypes.c_void_p, ctypes.c_uint64, ctypes.c_size_t, MMIO_READ, ctypes.c_void_p,
                                    MMIO_WRITE, ctypes.c_void_p]
        lib.uc_mmio_map.restype = ctypes.c_int
        lib.uc_emu_stop.argtypes = [ctypes.c_void_p]
        lib.uc_mem_protect.argtypes = [ctypes.c_void_p, ctypes.c_uint64, ctypes.c_size_t, ctypes.c_uint32]
        lib.uc_mem_protect.restype = ctypes.c_int
        _unicorn = lib
    return _unicorn


def library() -> ctypes.CDLL:
    global _lib
    if _lib is None:
        lib = ctypes.CDLL(str(library_path()))
        vp, i32, u32 = ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32
        for name, args, res in (("hb_attach", [vp, vp], i32), ("hb_refresh", [vp], None),
                                ("hb_pend", [vp, i32, i32], None), ("hb_set_level", [vp, i32, i32], None),
                                ("hb_execution_priority", [vp, vp], i32), ("hb_wakes", [vp, vp], i32),
                                ("hb_enter", [vp, vp, i32, u32], u32), ("hb_take", [vp, vp, u32], u32),
                                ("hb_schedule_raise", [vp, i32, i32, ctypes.c_uint64, ctypes.c_uint64], None),
                                ("hb_fire_raises", [vp], i32), ("hb_read_pc", [vp], u32),
                                ("hb_run_ended", [vp, vp], u32), ("hb_cycles_now", [vp, vp], ctypes.c_uint64),
                                ("hb_flash_caches_reset", [vp, i32, i32], None),
                                ("hb_state_size", [], ctypes.c_size_t), ("hb_wires_size", [], ctypes.c_size_t),
                                ("hb_qw_set", [vp, u32], None),
                                ("hb_qw_edges_at", [vp, ctypes.c_uint64], ctypes.c_int64),
                                ("hb_map_wired", [vp, vp, vp, ctypes.c_uint64, ctypes.c_uint64, vp, vp], i32),
                                ("hb_map_ppb", [vp, vp, ctypes.c_uint64, ctypes.c_uint64, vp, vp], i32),
                                ("hb_icsr_read", [vp], u32), ("hb_icsr_write", [vp, u32], None),
                                ("hb_usart_irq", [vp, i32], None), ("hb_usart_settle", [vp, i32], None),
                                ("hb_usart_receive", [vp, i32, ctypes.c_uint64, ctypes.c_uint64, ctypes.c_char_p, i32],
                                 i32),
                                ("hb_usart_tx_take", [vp, i32, vp, vp, i32], i32),
                                ("hb_usarts_settle", [vp], ctypes.c_uint64), ("hb_div0_trap", [vp, vp, i32], i32)):
            fn = getattr(lib, name)
            fn.argtypes, fn.restype = args, res
        if lib.hb_state_size() != ctypes.sizeof(HookState):
            raise FirmwareError(f"{SOURCE}: hb_state is {lib.hb_state_size()} bytes, the Python view "
                                f"{ctypes.sizeof(HookState)}")
        if lib.hb_wires_size() != ctypes.sizeof(Wires):
            raise FirmwareError(f"{SOURCE}: hb_wires is {lib.hb_wires_size()} bytes, the Python view "
                                f"{ctypes.sizeof(Wires)}")
        _lib = lib
    return _lib


def attach(uc: object) -> HookState:
    """Register the C block hook on this unicorn instance; the state it shares with Python."""
    lib = library()
    state = HookState()
    handle = getattr(uc, "_uch")
    err = lib.hb_attach(handle, ctypes.byref(state))
    if err != 0:
        raise FirmwareError(f"unicorn: uc_hook_add for the f446 block hook failed (error {err})")
    return state
