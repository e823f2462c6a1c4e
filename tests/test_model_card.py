"""The model card and the README carry the tables `tools/card_tables.py` makes from the shipped evaluation JSON
(no figure is copied by hand), and every shipped report was made under the current version of each protocol
it ran."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

from machagrasp.evaluation import render_report
from machagrasp.sim import PROTOCOL_VERSIONS

ROOT = Path(__file__).resolve().parents[1]
EVAL = ROOT / "static_assets" / "checkpoints" / "eval"


def _tables():
    spec = importlib.util.spec_from_file_location("card_tables", ROOT / "tools" / "card_tables.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _json(name: str) -> dict:
    return json.loads((EVAL / f"{name}.json").read_text())


def test_model_card_tables_are_made_from_the_shipped_results() -> None:
    t = _tables()
    card = (ROOT / "static_assets" / "checkpoints" / "MODEL_CARD.md").read_text()
    for table in (
        t.headline(_json("base_reproduction")),
        t.headline(_json("base_proposals"), "proposal"),
        t.anchors(_json("base_reproduction")),
        t.anchors(_json("base_proposals"), "proposal"),
        t.fewshot(_json("fewshot")),
        t.seeds(_json("seeds")),
    ):
        assert table in card, table.splitlines()[2]


def test_readme_anchors_table_is_made_from_the_shipped_results() -> None:
    table = _tables().readme(_json("base_reproduction"), _json("fewshot"))
    assert table in (ROOT / "README.md").read_text()


@pytest.mark.parametrize("path", sorted(EVAL.glob("*.json")), ids=lambda p: p.stem)
def test_every_report_ran_the_current_protocol_versions(path: Path) -> None:
    out = json.loads(path.read_text())
    for protocol in out["protocols"]:
        assert out["protocol_versions"][protocol] == PROTOCOL_VERSIONS[protocol], (path.name, protocol)


@pytest.mark.parametrize(
    "path", sorted(p for p in EVAL.rglob("*.json") if p.with_suffix(".md").exists()), ids=lambda p: p.stem
)
def test_every_shipped_report_is_its_json_rendered(path: Path) -> None:
    """The markdown beside each result is ``render_report`` of that JSON: re-rendering changes nothing."""
    assert path.with_suffix(".md").read_text() == render_report(json.loads(path.read_text()))
