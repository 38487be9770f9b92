#!/usr/bin/env python3
"""The conformance suite: ST's own STM32CubeF4 examples for the STM32F446 boards, built from their
STM32CubeIDE projects, run on the emulated chip with `hilbench chip run`, judged by what their
readme.txt says (tools/st_examples.toml), and the results table printed.

    python tools/st_examples.py --mirrors /work/.mirror [--only PATTERN] [--jobs N] [--markdown FILE]

--mirrors (or $ST_MIRRORS): a folder of bare git mirrors named OWNER+NAME/repo, as the fetch tool
leaves them: STMicroelectronics+STM32CubeF4 and its submodules (stm32f4xx-hal-driver,
cmsis-device-f4, stm32f4xx-nucleo-bsp, stm32f4xx-nucleo-144-bsp, stm32446e-eval-bsp,
stm32-bsp-common, ...). Nothing is fetched: the sources are exported once (each submodule at the
commit CubeF4 records, else the mirror's newest, noted) into --work (default
$TMPDIR/hilbench-st-examples), where the objects and ELFs are kept between runs.

The builder is generic: each example's STM32CubeIDE `.project` gives its linked sources
(PARENT-n-PROJECT_LOC paths; folders linked whole) and the files in its STM32CubeIDE folder
(startup, syscalls, sysmem); `.cproject`'s Debug configuration gives the defines, include paths,
excluded sources and the linker script. arm-none-eabi-gcc builds it as STM32CubeIDE does (-mcpu=
cortex-m4, hard float, nano + nosys specs, --gc-sections), -O2 -g.

Each ELF runs for 3 s of virtual time on its board's preset (the board's user button pressed at
1.0 s and 2.0 s for 0.1 s), its LEDs traced, every USART's output kept. Results:

  pass         the run ended without a fault, no Error_Handler, and the table's criteria hold
  unmodelled   the firmware used a peripheral or register the chip model does not implement
  fault        the core faulted (HardFault, BusFault, ...)
  hang         the run did not reach 3 s of virtual time within --timeout of wall time
  fail         it ran, but Error_Handler was reached or a criterion does not hold
  needs-other  the readme needs another board, a shield, a USB host or an external signal
  build-error  it did not build (the compiler's first error is shown)
Exit status: 0 when every judged example passed, 1 otherwise, 2 on bad input.
"""

from __future__ import annotations

import argparse
import fnmatch
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tools/st_examples.toml"
CUBE = "STMicroelectronics+STM32CubeF4"
BOARD_FOLDERS = {"STM32446E-Nucleo": "nucleo-f446re", "STM32F446ZE-Nucleo": "nucleo-f446ze",
                 "STM32446E_EVAL": "stm32446e-eval"}
CUBE_PATHS = ["Drivers/CMSIS/Include", "Drivers/BSP/Adafruit_Shield", "Middlewares", "Utilities",
              *(f"Projects/{b}" for b in BOARD_FOLDERS)]
ARCH = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
CFLAGS = [*ARCH, "-std=gnu11", "-O2", "-g", "-ffunction-sections", "-fdata-sections", "--specs=nano.specs"]
ASFLAGS = [*ARCH, "-g", "-x", "assembler-with-cpp", "--specs=nano.specs"]
LDFLAGS = [*ARCH, "--specs=nosys.specs", "--specs=nano.specs", "-Wl,--gc-sections", "-static",
           "-Wl,--start-group", "-lc", "-lm", "-Wl,--end-group"]
SECONDS = 3.0
PRESSES = ("PC13@1.0", "PC13@2.0")
RESULTS = ("pass", "unmodelled", "fault", "hang", "fail", "needs-other", "build-error")


class Bad(Exception):
    """Bad input: one line, exit 2."""


def git(repo: Path, *args: str) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, check=False)


def export(repo: Path, commit: str, paths: list[str], dest: Path) -> int:
    """Write the files of `paths` (all with none) at `commit` under `dest`; the number of blobs the
    mirror lacks (a mirror may leave out large files), which are skipped."""
    listing = git(repo, "ls-tree", "-r", "-z", commit, "--", *paths).stdout.split(b"\0")
    entries = []
    for item in listing:
        if not item:
            continue
        meta, _, name = item.partition(b"\t")
        mode, kind, sha = meta.split()
        if kind == b"blob":
            entries.append((mode, sha.decode(), name.decode()))
    batch = subprocess.run(["git", "-C", str(repo), "cat-file", "--batch"], capture_output=True, check=True,
                           input="".join(f"{sha}\n" for _, sha, _ in entries).encode()).stdout
    at, missing = 0, 0
    for mode, sha, name in entries:
        end = batch.index(b"\n", at)
        header = batch[at:end].split()
        at = end + 1
        if header[-1] == b"missing":
            missing += 1
            continue
        size = int(header[2])
        data, at = batch[at:at + size], at + size + 1
        target = dest / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if mode == b"120000":   # a symbolic link: its target as a file is enough for a build
            continue
        target.write_bytes(data)
    return missing


def _submodules(cube: Path, mirrors: Path) -> list[tuple[str, Path]]:
    """(path in CubeF4, its mirror) of every submodule whose mirror is in --mirrors."""
    found = []
    modules = git(cube, "show", "HEAD:.gitmodules").stdout.decode()
    for path, url in re.findall(r"path\s*=\s*(\S+)\s*\n\s*url\s*=\s*(\S+)", modules):
        name = url.rstrip("/").removesuffix(".git").split("/")[-1]
        # GitHub treats - and _ alike in a name; the mirrors use the repository's own spelling.
        for n in (name, name.replace("_", "-")):
            repo = mirrors / f"STMicroelectronics+{n}" / "repo"
            if (repo / "HEAD").is_file():
                found.append((path, repo))
                break
    return found


def _export_submodule(cube: Path, head: str, path: str, repo: Path, dest: Path) -> dict[str, object]:
    """One submodule at the commit CubeF4 records (else the mirror's newest, noted)."""
    entry = git(cube, "ls-tree", head, path).stdout.decode().split()
    recorded = entry[2] if len(entry) >= 3 and entry[1] == "commit" else None
    have = recorded is not None and git(repo, "cat-file", "-e", f"{recorded}^{{commit}}").returncode == 0
    commit = recorded if have else git(repo, "rev-parse", "HEAD").stdout.decode().strip()
    lacks = export(repo, commit, [], dest / path)
    return {"mirror": repo.parent.name, "recorded": recorded, "used": commit, "missing_blobs": lacks}


def prepare_sources(mirrors: Path, work: Path) -> Path:
    """CubeF4's boards and drivers with each submodule whose mirror is there, once, into work/src
    (a submodule whose mirror arrived later is added on the next run)."""
    cube = mirrors / CUBE / "repo"
    if not (cube / "HEAD").is_file():
        raise Bad(f"--mirrors {mirrors}: no {CUBE}/repo there (a bare git mirror of STM32CubeF4)")
    src = work / "src"
    stamp = src / "VERSIONS.json"
    if stamp.is_file():
        versions = json.loads(stamp.read_text())
        added = False
        for path, repo in _submodules(cube, mirrors):
            if path not in versions["submodules"]:
                versions["submodules"][path] = _export_submodule(cube, versions["STM32CubeF4"], path, repo, src)
                added = True
        if added:
            stamp.write_text(json.dumps(versions, indent=1))
        return src
    head = git(cube, "rev-parse", "HEAD").stdout.decode().strip()
    tmp = work / "src.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    missing = export(cube, head, CUBE_PATHS, tmp)
    versions = {"STM32CubeF4": head, "missing_blobs": missing, "submodules": {}}
    for path, repo in _submodules(cube, mirrors):
        versions["submodules"][path] = _export_submodule(cube, head, path, repo, tmp)
    (tmp / "VERSIONS.json").write_text(json.dumps(versions, indent=1))
    shutil.rmtree(src, ignore_errors=True)
    tmp.rename(src)
    return src


# -- the STM32CubeIDE project --

def _resolve(uri: str, project_loc: Path) -> Path | None:
    uri = re.sub(r"\$(%7B|\{)|(%7D|\})", "", uri)
    m = re.match(r"PARENT-(\d+)-PROJECT_LOC/(.*)", uri)
    if m:
        base = project_loc
        for _ in range(int(m.group(1))):
            base = base.parent
        return base / m.group(2)
    m = re.match(r"PROJECT_LOC/(.*)", uri)
    if m:
        return project_loc / m.group(1)
    return Path(uri) if uri.startswith("/") else None


@dataclass
class Project:
    sources: list[tuple[str, Path]]        # (the name in the project, the file)
    defines: list[str]
    includes: list[Path]
    asm_defines: list[str]
    linker_script: Path | None
    excludes: list[str]
    notes: list[str] = field(default_factory=list)


def read_project(cide: Path) -> Project:
    notes: list[str] = []
    sources: list[tuple[str, Path]] = []
    for link in ET.parse(cide / ".project").getroot().iter("link"):
        name, kind = link.findtext("name") or "", link.findtext("type") or "1"
        real = _resolve(link.findtext("locationURI") or link.findtext("location") or "", cide)
        if real is None:
            notes.append(f"unresolved link {name}")
        elif kind == "2":
            sources += [(f"{name}/{f.relative_to(real)}", f) for f in sorted(real.rglob("*")) if f.is_file()]
        else:
            sources.append((name, real))
    for f in sorted(cide.rglob("*")):
        rel = f.relative_to(cide)
        if f.is_file() and not f.name.startswith(".") and rel.parts[0] not in ("Debug", "Release"):
            sources.append((str(rel), f))
    root = ET.parse(cide / ".cproject").getroot()
    configs = root.findall(".//cconfiguration")
    config = next((c for c in configs if "debug" in (c.get("id") or "").lower()), configs[0])
    defines: list[str] = []
    includes: list[str] = []
    asm_defines: list[str] = []
    script = None
    for opt in config.iter("option"):
        kind = opt.get("superClass") or ""
        values = [v.get("value") or "" for v in opt.findall("listOptionValue")]
        if kind.endswith("c.compiler.option.definedsymbols"):
            defines += values
        elif kind.endswith("c.compiler.option.includepaths"):
            includes += values
        elif kind.endswith("assembler.option.definedsymbols"):
            asm_defines += values
        elif kind.endswith("c.linker.option.script"):
            script = opt.get("value")
    excludes = [p for e in config.iter("entry") if e.get("kind") == "sourcePath" and e.get("excluding")
                for p in (e.get("excluding") or "").split("|")]
    debug = cide / "Debug"
    include_dirs = [(debug / re.sub(r"\$\{ProjDirPath\}", str(cide), i)).resolve() for i in includes]
    ld = None
    if script:
        m = re.match(r"\$\{workspace_loc:/\$\{ProjName\}/?(.*)\}$", script)
        script = m.group(1) if m else re.sub(r"\$\{ProjDirPath\}/?", "", script)
        ld = (cide / script).resolve() if not Path(script).is_absolute() else Path(script)
    return Project(sources, defines, include_dirs, asm_defines, ld, excludes, notes)


def _excluded(name: str, excludes: list[str]) -> bool:
    return any(name == p or name.startswith(p.rstrip("/") + "/") or fnmatch.fnmatch(name, p) for p in excludes if p)


def _compile(src: Path, obj_dir: Path, flags: list[str], cache: Path) -> tuple[Path | None, str]:
    pre = subprocess.run(["arm-none-eabi-gcc", *flags, "-E", str(src)], capture_output=True)
    if pre.returncode != 0:
        return None, pre.stderr.decode(errors="replace")
    key = hashlib.sha256(pre.stdout + "\0".join(flags).encode() + src.name.encode()).hexdigest()[:24]
    cached = cache / f"{key}.o"
    obj = obj_dir / f"{src.stem}-{hashlib.sha1(str(src).encode()).hexdigest()[:6]}.o"
    if not cached.is_file():
        cc = subprocess.run(["arm-none-eabi-gcc", *flags, "-c", str(src), "-o", str(obj)], capture_output=True)
        if cc.returncode != 0:
            return None, cc.stderr.decode(errors="replace")
        tmp = cache / f"{key}.o.{os.getpid()}.{id(obj)}"
        shutil.copyfile(obj, tmp)
        os.replace(tmp, cached)
    else:
        shutil.copyfile(cached, obj)
    return obj, ""


def build(example_dir: Path, out: Path, cache: Path) -> tuple[Path | None, str]:
    """(the ELF, "") or (None, the first error)."""
    cide = example_dir / "STM32CubeIDE"
    if not (cide / ".project").is_file() or not (cide / ".cproject").is_file():
        return None, "no STM32CubeIDE project"
    project = read_project(cide)
    if project.linker_script is None or not project.linker_script.is_file():
        return None, f"no linker script ({project.linker_script})"
    obj_dir = out / "obj"
    shutil.rmtree(obj_dir, ignore_errors=True)
    obj_dir.mkdir(parents=True)
    include = [f"-I{i}" for i in project.includes]
    cflags = [*CFLAGS, *(f"-D{d}" for d in project.defines), *include]
    asflags = [*ASFLAGS, *(f"-D{d}" for d in project.asm_defines), *include]
    objects: list[Path] = []
    for name, src in project.sources:
        suffix = src.suffix.lower()
        if suffix not in (".c", ".s") or _excluded(name, project.excludes):
            continue
        if not src.is_file():
            return None, f"missing source {name} ({src}): its mirror is not in --mirrors"
        obj, err = _compile(src, obj_dir, cflags if suffix == ".c" else asflags, cache)
        if obj is None:
            first = next((line for line in err.splitlines() if "error" in line), err.strip()[:300])
            return None, f"{src.name}: {first}"
        objects.append(obj)
    elf = out / "firmware.elf"
    link = subprocess.run(["arm-none-eabi-gcc", *LDFLAGS, f"-T{project.linker_script}", "-o", str(elf),
                           *map(str, objects)], capture_output=True)
    if link.returncode != 0:
        err = link.stderr.decode(errors="replace")
        return None, "link: " + next((line for line in err.splitlines() if "error" in line or "undefined" in line),
                                     err.strip()[:300])
    return elf, ""


# -- judging --

@dataclass
class Outcome:
    example: str
    board: str
    result: str
    detail: str = ""
    wall_s: float = 0.0


def judge(example: str, board: str, rule: dict[str, object], run: dict) -> Outcome:   # type: ignore[type-arg]
    outcome = run.get("outcome")
    message = (run.get("message") or "").replace("firmware fault: ", "")
    wall = float(run.get("wall_s") or 0.0)
    if outcome == "unmodelled":
        message = message.split("; the bench stops rather")[0]
        m = re.search(r"(read|write) of (\S+) \(", message)
        where = re.search(r"at PC (0x[0-9a-f]+ \([^)]*\))", message)
        what = f"{m.group(2)} ({m.group(1)})" if m else re.sub(r" \(?at PC .*", "", message)[:100]
        return Outcome(example, board, "unmodelled", what + (f" at {where.group(1)}" if where else ""), wall)
    if outcome in ("fault", "rule"):
        return Outcome(example, board, "fault", message[:160], wall)
    if outcome == "timeout":
        return Outcome(example, board, "hang", message[:160], wall)
    if outcome != "ran":
        return Outcome(example, board, "fail", f"{outcome}: {message[:120]}", wall)
    problems: list[str] = []
    if run.get("error_handler"):
        problems.append(f"reached {run['error_handler']}")
    pins = {**{p["label"]: p for p in run["pins"].values()}, **run["pins"]}
    for name in rule.get("on", []):   # type: ignore[union-attr]
        pin = pins.get(name, {})
        if pin.get("level") != 1:
            problems.append(f"{name} not on")
        elif pin.get("driver") not in ("mcu", None):   # high by its pull: an output the model does not drive
            problems.append(f"{name} high only by its {pin.get('driver')} ({pin.get('mode')}: not driven)")
    for name in rule.get("off", []):   # type: ignore[union-attr]
        if pins.get(name, {}).get("level") != 0:
            problems.append(f"{name} on")
    for name, least in dict(rule.get("toggles", {})).items():   # type: ignore[arg-type]
        got = pins.get(name, {}).get("toggles", 0)
        if got < least:
            problems.append(f"{name} toggled {got} times (expected >= {least})")
    for name, most in dict(rule.get("toggles_max", {})).items():   # type: ignore[arg-type]
        got = pins.get(name, {}).get("toggles", 0)
        if got > most:
            problems.append(f"{name} toggled {got} times (expected <= {most})")
    text = "".join(run.get("usarts", {}).values())
    wanted = rule.get("console")
    if isinstance(wanted, str) and wanted not in text:
        problems.append(f"console lacks {wanted!r}" + (f" (got {text[:40]!r})" if text else " (nothing sent)"))
    if problems:
        return Outcome(example, board, "fail", "; ".join(problems), wall)
    return Outcome(example, board, "pass", "", wall)


def run_one(example: str, src: Path, work: Path, cache: Path, table: dict, timeout_s: float,   # type: ignore[type-arg]
            judge_only: bool = False) -> Outcome:
    parts = example.split("/")
    board = BOARD_FOLDERS[parts[1]]
    rule = table.get(example, {})
    if "needs" in rule:
        return Outcome(example, board, "needs-other", str(rule["needs"]))
    out = work / "build" / example.replace("/", "+")
    if judge_only:
        if (out / "build-error.txt").is_file():
            return Outcome(example, board, "build-error", (out / "build-error.txt").read_text()[:200])
        if not (out / "run.json").is_file():
            return Outcome(example, board, "fail", "not run yet (run without --judge-only)")
        return judge(example, board, rule, json.loads((out / "run.json").read_text()))
    (out / "build-error.txt").unlink(missing_ok=True)
    elf, err = build(src / example, out, cache)
    if elf is None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "build-error.txt").write_text(err)
        return Outcome(example, board, "build-error", err[:200])
    pins = [str(p) for p in rule.get("pins", [])]
    cmd = [sys.executable, "-m", "hilbench", "chip", "run", str(elf), "--board", board, "--seconds", f"{SECONDS:g}",
           "--console", "none", "--json", str(out / "run.json"), "--timeout", f"{timeout_s:g}"]
    for press in rule.get("presses", PRESSES):
        cmd += ["--press", str(press)]
    if pins:
        from hilbench.devices.f446.boards import BOARDS   # the board's LEDs, then the table's pins

        cmd += ["--trace-pins", ",".join([*BOARDS[board].leds.values(), *pins])]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s + 60, cwd=ROOT)
    if proc.returncode == 2 or not (out / "run.json").is_file():
        return Outcome(example, board, "fail", f"hilbench chip run: {proc.stderr.strip()[-200:]}")
    return judge(example, board, rule, json.loads((out / "run.json").read_text()))


def examples_in(src: Path) -> list[str]:
    found = []
    for folder in BOARD_FOLDERS:
        base = src / "Projects" / folder
        found += sorted(str(p.parent.parent.relative_to(src)) for p in base.rglob("STM32CubeIDE/.project"))
    return found


def markdown(outcomes: list[Outcome]) -> str:
    lines = ["| example | board | result | detail |", "|---|---|---|---|"]
    for o in outcomes:
        name = o.example.split("/", 2)[2]
        lines.append(f"| {name} | {o.board} | {o.result} | {o.detail.replace('|', '/')} |")
    return "\n".join(lines)


def score_line(outcomes: list[Outcome]) -> str:
    counts = {r: sum(o.result == r for o in outcomes) for r in RESULTS}
    return f"{len(outcomes)} examples: " + ", ".join(f"{counts[r]} {r}" for r in RESULTS if counts[r])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mirrors", default=os.environ.get("ST_MIRRORS"), metavar="DIR",
                    help="folder of OWNER+NAME/repo bare git mirrors (default $ST_MIRRORS)")
    ap.add_argument("--work", default=str(Path(tempfile.gettempdir()) / "hilbench-st-examples"), metavar="DIR",
                    help="where the sources, objects and ELFs go (kept between runs)")
    ap.add_argument("--only", action="append", default=[], metavar="PATTERN",
                    help="only the examples whose path matches this glob or substring (repeatable), e.g. "
                    "'*F446ZE*/GPIO_*' or UART_Printf")
    ap.add_argument("--jobs", type=int, default=2, metavar="N", help="examples built and run at once (default 2)")
    ap.add_argument("--timeout", type=float, default=60.0, metavar="S",
                    help="wall-clock limit of one run (default 60): past it, a hang")
    ap.add_argument("--judge-only", action="store_true",
                    help="judge the runs already in --work again (after a change to tools/st_examples.toml): "
                    "no build, no run")
    ap.add_argument("--markdown", metavar="FILE", help="also write the score and table as Markdown")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    args = ap.parse_args(argv)
    try:
        if not args.mirrors:
            raise Bad("--mirrors DIR (or $ST_MIRRORS): the folder of bare git mirrors is needed")
        if args.jobs < 1:
            raise Bad(f"--jobs {args.jobs}: expected an integer >= 1")
        if shutil.which("arm-none-eabi-gcc") is None:
            raise Bad("arm-none-eabi-gcc is not on PATH (tools/install-system-deps.sh installs it)")
        table = tomllib.loads(TABLE.read_text())["example"]
        work = Path(args.work)
        src = prepare_sources(Path(args.mirrors), work)
    except Bad as exc:
        print(f"st_examples: error: {exc}", file=sys.stderr)
        return 2
    cache = work / "objcache"
    cache.mkdir(parents=True, exist_ok=True)
    chosen = [e for e in examples_in(src)
              if not args.only or any(fnmatch.fnmatch(e, p) or p in e for p in args.only)]
    if not chosen:
        print("st_examples: error: no example matches --only", file=sys.stderr)
        return 2
    with ThreadPoolExecutor(args.jobs) as pool:
        outcomes = []
        for o in pool.map(lambda e: run_one(e, src, work, cache, table, args.timeout, args.judge_only), chosen):
            outcomes.append(o)
            print(f"[{len(outcomes)}/{len(chosen)}] {o.example}: {o.result}", file=sys.stderr, flush=True)
    width = max(len(o.example) for o in outcomes)
    for o in outcomes:
        print(f"{o.example:<{width}}  {o.result:<11}  {o.detail}")
    print(score_line(outcomes))
    if args.markdown:
        Path(args.markdown).write_text(f"{score_line(outcomes)}\n\n{markdown(outcomes)}\n")
    if args.json:
        Path(args.json).write_text(json.dumps([o.__dict__ for o in outcomes], indent=1))
    judged = [o for o in outcomes if o.result != "needs-other"]
    return 0 if all(o.result == "pass" for o in judged) else 1


if __name__ == "__main__":
    sys.exit(main())
