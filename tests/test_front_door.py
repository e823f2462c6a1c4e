"""The front door: the README's snippet holds a grasp, every command answers ``--help``, and the installed
environment is exactly the lock file."""

from __future__ import annotations

import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import pytest

from machagrasp.cli import COMMANDS
from machagrasp.cli import main as cli_main

ROOT = Path(__file__).resolve().parent.parent


def _readme_snippet() -> str:
    text = (ROOT / "README.md").read_text()
    section = text.split("## In five lines", 1)[1]
    match = re.search(r"```python\n(.*?)```", section, re.S)
    assert match, "README: no python block under 'In five lines'"
    return match.group(1)


def test_readme_snippet_shows_a_grasp_that_holds() -> None:
    snippet = _readme_snippet()
    assert len([line for line in snippet.splitlines() if line and not line.startswith("from")]) <= 5
    run = subprocess.run(
        [sys.executable, "-c", snippet], cwd=ROOT, capture_output=True, text=True, timeout=300, check=False
    )
    assert run.returncode == 0, run.stderr[-2000:]
    assert "HoldResult(success=True, reason='ok'" in run.stdout, run.stdout[-2000:]


@pytest.mark.parametrize("words", list(COMMANDS), ids=" ".join)
def test_every_command_answers_help(words: tuple[str, ...], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        cli_main([*words, "--help"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert "usage" in out.lower() and "--help" in out, out[:500]


def test_top_level_help_lists_every_command() -> None:
    run = subprocess.run(
        [sys.executable, "-m", "machagrasp.cli", "--help"], capture_output=True, text=True, check=False
    )
    assert run.returncode == 0
    for words in COMMANDS:
        assert " ".join(words) in run.stdout


def test_viewer_answers_help(capsys: pytest.CaptureFixture[str]) -> None:
    from app.main import main as viewer_main

    with pytest.raises(SystemExit) as stop:
        viewer_main(["--help"])
    assert stop.value.code == 0
    out = capsys.readouterr().out
    assert "--hand" in out and "--host" in out


def _locked() -> dict[str, str]:
    lines = (ROOT / "requirements.lock").read_text().splitlines()
    pins = [line.split("==") for line in lines if line and not line.startswith("#")]
    assert all(len(p) == 2 for p in pins), "requirements.lock: every line is name==version"
    return {name: version for name, version in pins}


def test_lock_pins_every_dependency_exactly() -> None:
    locked = {
        metadata.Distribution.from_name(n).metadata["Name"].lower().replace("_", "-") for n in _locked()
    }
    for name in ("torch", "mujoco", "trimesh", "numpy", "scipy", "manifold3d", "coacd", "viser", "yourdfpy"):
        assert name in locked
    requires = metadata.requires("machagrasp") or []
    direct = {re.split(r"[ ;<>=!\[]", r, maxsplit=1)[0].lower().replace("_", "-") for r in requires}
    assert direct <= locked, direct - locked


def test_installed_environment_is_the_lock() -> None:
    """`make install` / .ci/run install requirements.lock; anything else installed differently shows here."""
    wrong = {}
    for name, version in _locked().items():
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = "missing"
        if installed != version:
            wrong[name] = (version, installed)
    assert not wrong, f"installed != requirements.lock (run `make install`): {wrong}"
