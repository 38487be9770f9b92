"""The documentation: the MkDocs site builds with no broken link or anchor, every command the
tutorials show runs as shown, and the pages cite only what a clone has.

Commands the tutorials show are the fenced `sh` blocks of docs/tutorials/*.md and of the README.
Each page's blocks run in order in one temporary folder, each block as its own bash script
(`set -euo pipefail`) started in that folder, with the running venv's `hilbench` and `pytest`
first on PATH. A line that needs hardware says so in a comment (`# needs a board`) and is skipped
with that reason; `make test` is the suite this test is part of and is not run from it. `make`
lines run in the checkout (`make -C <checkout>`) and only from the checkout's own .venv, as
`make test` runs them.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"
VENV_BIN = Path(sys.executable).parent
TUTORIAL_PAGES = [REPO / "README.md", *sorted((DOCS / "tutorials").glob("*.md"))]
# A comment on a command line that keeps it from being run here, and why.
HARDWARE_MARKERS = {"# needs a board": "needs a board"}
NOT_RUN_HERE = {"make test": "the test suite this test is part of"}
BLOCK_TIMEOUT_S = 900
# CI sets it (.ci/run): there the site is built and the tutorials run, never skipped.
REQUIRED = bool(os.environ.get("HILBENCH_REQUIRE_DOCS"))


def _skip(reason: str) -> None:
    if REQUIRED:
        pytest.fail(f"HILBENCH_REQUIRE_DOCS is set, but {reason}")
    pytest.skip(reason)


def _sh_blocks(page: Path) -> list[str]:
    """The page's fenced ```sh blocks, in order."""
    return re.findall(r"^```sh\n(.*?)^```", page.read_text(encoding="utf-8"), flags=re.S | re.M)


def _skip_reason(line: str) -> str | None:
    for marker, reason in HARDWARE_MARKERS.items():
        if marker in line:
            return reason
    command = line.split("#", 1)[0].strip()
    return NOT_RUN_HERE.get(command)


def _runnable(block: str) -> str:
    """The block as a script: lines marked as not run here left out, `make` run in the checkout."""
    lines = []
    for line in block.splitlines():
        if _skip_reason(line) is None:
            lines.append(re.sub(r"^make ", f'make -C "{REPO}" ', line))
    return "\n".join(lines)


def _page_id(page: Path) -> str:
    return str(page.relative_to(REPO))


def _skipped_lines() -> list[tuple[str, str, str]]:
    return [(_page_id(page), line.strip(), reason)
            for page in TUTORIAL_PAGES for block in _sh_blocks(page) for line in block.splitlines()
            if (reason := _skip_reason(line)) is not None]


def test_the_tutorials_show_commands():
    """The extraction finds the commands (a change of fence style would otherwise test nothing)."""
    for page in TUTORIAL_PAGES:
        assert _sh_blocks(page), f"{_page_id(page)}: no ```sh block"
    assert any("hilbench run" in block for block in _sh_blocks(REPO / "README.md"))


@pytest.mark.slow
@pytest.mark.parametrize("page", TUTORIAL_PAGES, ids=_page_id)
def test_every_tutorial_command_runs(page: Path, tmp_path: Path):
    if not (VENV_BIN / "hilbench").exists():
        _skip(f"no hilbench beside {sys.executable}: the tutorials run the venv's hilbench")
    blocks = [_runnable(block) for block in _sh_blocks(page)]
    uses_make = any(re.search(r"^make ", block, flags=re.M) for block in blocks)
    if uses_make and Path(sys.prefix).resolve() != (REPO / ".venv").resolve():
        _skip("its `make` commands use the checkout's .venv, and this is another Python "
                    f"({sys.prefix}); `make test` runs from the checkout's")
    env = {**os.environ, "PATH": f"{VENV_BIN}{os.pathsep}{os.environ.get('PATH', '')}",
           "HILBENCH_RUNS_DIR": str(tmp_path / "runs"), "NO_MKDOCS_2_WARNING": "1"}
    env.pop("PYTEST_ADDOPTS", None)
    for number, script in enumerate(blocks, 1):
        if not script.strip():
            continue
        done = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=BLOCK_TIMEOUT_S, stdin=subprocess.DEVNULL)
        assert done.returncode == 0, (f"{_page_id(page)}, sh block {number} exited {done.returncode}:\n"
                                      f"{script}\n--- stdout ---\n{done.stdout[-4000:]}\n"
                                      f"--- stderr ---\n{done.stderr[-4000:]}")


@pytest.mark.parametrize("page, line, reason", _skipped_lines() or [pytest.param("-", "-", "-", marks=pytest.mark.skip(
    reason="no command of the tutorials is marked as not run here"))])
def test_commands_marked_as_not_run_here(page: str, line: str, reason: str):
    """Each command the tutorials show but this test does not run, listed with the page's reason."""
    pytest.skip(f"{page}: `{line}`: {reason}")


def test_mkdocs_build_strict(tmp_path: Path):
    """`mkdocs build --strict`: no broken link, no missing anchor, no page left out of the nav."""
    if importlib.util.find_spec("mkdocs") is None:
        _skip("mkdocs is not installed (it is in the dev extra: make setup installs it)")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--config-file",
                           str(REPO / "mkdocs.yml"), "--site-dir", str(tmp_path / "site")],
                          capture_output=True, text=True, env=env, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / "site" / "index.html").exists()
    assert (tmp_path / "site" / "tutorials" / "first-run" / "index.html").exists()


def test_the_readme_is_short_and_its_links_exist():
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert len(readme.splitlines()) <= 200
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", readme)
    local = [link for link in links if "://" not in link]
    assert local, "the README links to the docs"
    for link in local:
        assert (REPO / link).exists(), link


def _checkout_files() -> set[str]:
    """Every file of the checkout, relative to its root (the venv, git's folder and outputs aside)."""
    skip = {".venv", ".git", "build", "site", "runs", "sweeps", "__pycache__", ".hypothesis"}
    found = set()
    for folder, subfolders, files in os.walk(REPO):
        subfolders[:] = [name for name in subfolders if name not in skip]
        found.update(str(Path(folder, name).relative_to(REPO)) for name in files)
    return found


def test_the_docs_cite_only_files_in_the_repository():
    """A path in backticks on a docs page or the README is a file of the checkout (outputs and
    placeholders aside): its full path, or the end of one."""
    files = _checkout_files()
    for page in [REPO / "README.md", *DOCS.rglob("*.md")]:
        if "incoming" in page.parts:
            continue
        text = page.read_text(encoding="utf-8")
        for name in re.findall(r"`([\w./-]+\.(?:md|toml|py|c|h|ld|sh))`", text):
            if "<" in name or name.startswith(("runs/", "build/")) or "/" not in name:
                continue
            assert any(f == name or f.endswith("/" + name) for f in files), f"{page.relative_to(REPO)}: {name}"


def test_the_command_reference_is_current():
    """docs/reference/cli.md holds every command's --help as the parser prints it today."""
    done = subprocess.run([sys.executable, str(REPO / "tools" / "cli_reference.py"), "--check"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr


def test_help_points_to_the_docs_not_the_readme():
    """`--help` texts name a docs page where they send the reader on, and that page exists."""
    from hilbench.front.cli import build_parser

    sys.path.insert(0, str(REPO / "tools"))
    try:
        from cli_reference import _commands
    finally:
        sys.path.remove(str(REPO / "tools"))
    texts = "\n".join(parser.format_help() for _, parser in _commands(build_parser(), "hilbench"))
    assert "README:" not in texts and 'README "' not in texts
    # argparse wraps at spaces and hyphens (docs/how-/to/...): a path is whole once they are removed
    cited = set(re.findall(r"docs/[\w/-]+?\.md", re.sub(r"\s+", "", texts)))
    assert "docs/how-to/live-changes.md" in cited and "docs/how-to/panel.md" in cited
    for page in cited:
        assert (REPO / page).exists(), page
