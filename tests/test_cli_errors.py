"""Every command answers bad input with a one-line error and exit code 2, never a traceback."""

from __future__ import annotations

from pathlib import Path

import pytest

from machagrasp.cli import COMMANDS
from machagrasp.cli import main as cli_main

MISSING = "/nonexistent/machagrasp-test"


def _bad_inputs(tmp: Path) -> dict[tuple[str, ...], list[str]]:
    """One bad input per command (a missing file, an unknown hand, a malformed spec)."""
    return {
        ("hand", "inspect"): ["no_such_hand"],
        ("hand", "list"): ["--bogus-flag"],
        ("synth",): ["--out", str(tmp / "s"), "--objects", "procedural:many", "--hands", "allegro"],
        ("holdtest",): ["--data", MISSING],
        ("train-score",): [
            "--checkpoint",
            f"{MISSING}.safetensors",
            "--data",
            MISSING,
            "--out",
            str(tmp / "ts"),
        ],
        ("evaluate-selection",): ["--checkpoint", f"{MISSING}.safetensors", "--data", MISSING],
        ("synth-scored",): ["--out", str(tmp / "sc"), "--checkpoint", f"{MISSING}.safetensors"],
        ("stats",): [MISSING],
        ("pretrain-objects",): ["--objects", "procedural:x", "--out", str(tmp / "ae.safetensors")],
        ("train",): ["--data", MISSING, "--out", str(tmp / "run")],
        ("finetune",): [
            "--checkpoint",
            f"{MISSING}.safetensors",
            "--hand",
            "allegro",
            "--data",
            MISSING,
            "--out",
            str(tmp / "ft"),
        ],
        ("calibrate",): ["--checkpoint", f"{MISSING}.safetensors", "--data", MISSING],
        ("adapt",): ["--hand", "no_such_hand", "--out", str(tmp / "adapt")],
        ("predict",): ["--hand", "allegro", "--object", f"{MISSING}.obj"],
        ("evaluate",): ["--checkpoint", f"{MISSING}.safetensors", "--data", MISSING],
        ("bench", "hold"): ["--hand", "no_such_hand"],
        ("bench", "synth"): ["--hands", "no_such_hand"],
        ("bench", "proposals"): ["--hand", "no_such_hand"],
        ("bench", "predict"): ["--hand", "no_such_hand"],
        ("bench", "hands"): ["--n", "0"],
        ("hand", "generate"): [str(tmp / "hands"), "0"],
        ("card",): ["--files", f"{MISSING}.md"],
    }


def test_every_command_has_a_bad_input_case(tmp_path: Path) -> None:
    assert set(_bad_inputs(tmp_path)) == set(COMMANDS)


@pytest.mark.parametrize("words", list(COMMANDS), ids=" ".join)
def test_bad_input_is_one_line_and_exit_code_2(
    words: tuple[str, ...], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [*words, *_bad_inputs(tmp_path)[words]]
    try:
        code = cli_main(argv)
    except SystemExit as stop:  # tyro rejects malformed flags itself, with its usage text
        assert words == ("hand", "list"), "only the command without inputs is tested with a bad flag"
        err = capsys.readouterr().err
        assert stop.code == 2 and "Traceback" not in err and "Unrecognized options" in err
        return
    err = capsys.readouterr().err
    assert code == 2, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err


def test_viewer_bad_hand_is_one_line_and_exit_code_2(capsys: pytest.CaptureFixture[str]) -> None:
    from app.main import main as viewer_main

    assert viewer_main(["--hand", "no_such_hand", "--port", "0"]) == 2
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(err) == 1 and err[0].startswith("error: ")
