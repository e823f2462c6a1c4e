"""Code holds no history: no comment or docstring in ``machagrasp/`` or ``app/`` names an issue number or a
measured percentage. Figures and history live in MODEL_CARD.md, docs/design.md and CHANGELOG.md. The
allow-list holds the places where a percentage *defines* something (a protocol's squeeze, an interval's
confidence, a generator's odds), each by file and phrase."""

from __future__ import annotations

import ast
import io
import re
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HISTORY = re.compile(r"\bissue \d+|\d+(\.\d+)? ?%", re.IGNORECASE)

ALLOWED: tuple[tuple[str, str], ...] = (
    ("machagrasp/adapt/_heldout.py", "95 % Wilson interval"),
    ("machagrasp/bench_hands.py", "95 % Wilson intervals"),
    ("machagrasp/evaluation/_card.py", "95 % Wilson interval"),
    ("machagrasp/stats.py", "95 % Wilson score interval"),
    ("machagrasp/calibrate.py", "squeezes 10 % of each joint's range"),
    ("machagrasp/refine.py", "squeezes 10 % of each joint's range"),
    ("machagrasp/sim/_strict.py", "opened by 20 % of each flex joint's range"),
    ("machagrasp/sim/_strict.py", "squeeze of 10 % of the range"),
    ("machagrasp/sim/_anchors.py", "start 25 % of the way"),
    ("machagrasp/sim/_anchors.py", "15 % of the way toward the closing limits"),
    ("machagrasp/sim/_config.py", "25 % of the way toward open to 15 % toward closed"),
    ("machagrasp/training/step.py", "cosine decay to 1 % of the peak"),
    ("machagrasp/hand/procedural.py", "frame (55 %), a sphere pad on a fixed joint (15 %)"),
    ("machagrasp/hand/procedural.py", "in 60 % of the hands"),
    ("machagrasp/hand/procedural.py", "mirrors the first in 60 %"),
    (
        "machagrasp/hand/procedural.py",
        "behind the palm (20 %) and a small mount fixed there that all fingers hang off (25 %)",
    ),
    ("machagrasp/hand/procedural.py", "one actuator for every finger in 20 %"),
)


def prose(path: Path) -> list[tuple[int, str]]:
    """(line, text) of every comment and docstring (module, class, function and attribute) in ``path``."""
    src = path.read_text()
    found = [
        (tok.start[0], tok.string)
        for tok in tokenize.generate_tokens(io.StringIO(src).readline)
        if tok.type == tokenize.COMMENT
    ]
    for node in ast.walk(ast.parse(src)):
        body = getattr(node, "body", None)
        if not isinstance(body, list):
            continue
        for i, stmt in enumerate(body):
            is_doc = i == 0 and isinstance(
                node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef
            )
            after_assign = i > 0 and isinstance(body[i - 1], ast.Assign | ast.AnnAssign)
            doc = (
                stmt.value.value
                if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant)
                else None
            )
            if (is_doc or after_assign) and isinstance(doc, str):
                found += [(stmt.lineno + k, line) for k, line in enumerate(doc.splitlines())]
    return sorted(found)


def history_lines(folders: list[Path], allowed: tuple[tuple[str, str], ...]) -> tuple[list[str], set[int]]:
    """Comment and docstring lines naming an issue or a percentage that no ``allowed`` entry covers, and the
    indices of the entries that covered one."""
    bad, used = [], set()
    for folder in folders:
        for path in sorted(folder.rglob("*.py")):
            rel = path.relative_to(folder.parent).as_posix()
            for line, text in prose(path):
                if not HISTORY.search(text):
                    continue
                hits = [
                    k
                    for k, (f, phrase) in enumerate(allowed)
                    if f == rel and phrase in " ".join(text.split())
                ]
                used.update(hits)
                if not hits:
                    bad.append(f"{rel}:{line}: {text.strip()}")
    return bad, used


def test_the_scanner_finds_planted_history(tmp_path: Path) -> None:
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "m.py").write_text(
        '"""Module."""\n\nX = 1\n"""Held 93.5 % in a probe."""\n\n\ndef f():\n    # see issue 12\n'
        '    """Opens 20 % of the range."""\n    return "98 % in a string is output, not prose"\n'
    )
    bad, used = history_lines([pkg], (("pkg/m.py", "Opens 20 % of the range"),))
    assert [b.split(": ", 1)[1] for b in bad] == ["Held 93.5 % in a probe.", "# see issue 12"]
    assert used == {0}


def test_no_comment_or_docstring_names_an_issue_or_a_measured_percentage() -> None:
    bad, used = history_lines([ROOT / "machagrasp", ROOT / "app"], ALLOWED)
    assert not bad, "\n".join(bad)
    assert len(ALLOWED) <= 20
    assert used == set(range(len(ALLOWED))), [ALLOWED[k] for k in set(range(len(ALLOWED))) - used]
