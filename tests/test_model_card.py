"""The model card and the README carry the tables ``machagrasp card`` makes from the shipped evaluation JSON
(no figure is copied by hand), every shipped report names the protocol versions it ran, and each report's
Markdown is its JSON rendered."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from machagrasp.cli import main
from machagrasp.errors import ConfigError
from machagrasp.evaluation import render_report
from machagrasp.evaluation._card import MARKER, render_table, update_cards
from machagrasp.selection import render_selection
from machagrasp.sim import PROTOCOL_VERSIONS

ROOT = Path(__file__).resolve().parents[1]
EVAL = ROOT / "static_assets" / "checkpoints" / "eval"
CARDS = [ROOT / "static_assets" / "checkpoints" / "MODEL_CARD.md", ROOT / "README.md"]


def test_the_card_and_readme_tables_are_made_from_the_shipped_results() -> None:
    updates = update_cards(CARDS, EVAL, check=True)
    assert [u.tables for u in updates] == [20, 1]
    assert not any(u.changed for u in updates), [str(u.path) for u in updates if u.changed]
    assert main(["card", "--check"]) == 0


def test_a_table_that_drifts_from_its_results_is_found_and_remade(tmp_path: Path) -> None:
    card = tmp_path / "card.md"
    table = render_table("anchors base_reproduction", EVAL)
    card.write_text(f"intro\n<!-- table: anchors base_reproduction -->\n{table}\n<!-- /table -->\nend\n")
    assert not update_cards([card], EVAL, check=True)[0].changed
    figure = next(c for c in table.split(" | ") if c.endswith("]"))  # a cell such as "61.3 % [53–69]"
    card.write_text(card.read_text().replace(figure, "99.9 % [99–100]", 1))
    assert main(["card", "--check", "--files", str(card), "--results", str(EVAL)]) == 1
    assert main(["card", "--files", str(card), "--results", str(EVAL)]) == 0
    assert (
        card.read_text()
        == f"intro\n<!-- table: anchors base_reproduction -->\n{table}\n<!-- /table -->\nend\n"
    )
    with pytest.raises(ConfigError, match="unknown card table"):
        render_table("bogus base_reproduction", EVAL)


def test_a_result_names_the_protocol_versions_it_ran_in_its_tables(tmp_path: Path) -> None:
    """A result made before a protocol's version changed keeps its figures and says which version made them;
    nothing forces it to be re-run."""
    out = json.loads((EVAL / "base_reproduction.json").read_text())
    out["protocol_versions"]["paper"] = 1
    shutil.copytree(EVAL, tmp_path / "eval")
    (tmp_path / "eval" / "base_reproduction.json").write_text(json.dumps(out))
    table = render_table("anchors base_reproduction", tmp_path / "eval")
    assert "| paper/1 |" in table and f"| strict/{out['protocol_versions']['strict']} |" in table


@pytest.mark.parametrize("path", sorted(EVAL.glob("*.json")), ids=lambda p: p.stem)
def test_every_report_names_the_protocol_versions_it_ran(path: Path) -> None:
    out = json.loads(path.read_text())
    for protocol in out["protocols"]:
        version = out["protocol_versions"][protocol]
        assert 1 <= version <= PROTOCOL_VERSIONS[protocol], (path.name, protocol)
        rows = [r for r in out["results"] if r["protocol"] == protocol]
        assert rows and {r.get("protocol_version", version) for r in rows} == {version}, (path.name, protocol)


@pytest.mark.parametrize(
    "path", sorted(p for p in EVAL.rglob("*.json") if p.with_suffix(".md").exists()), ids=lambda p: p.stem
)
def test_every_shipped_report_is_its_json_rendered(path: Path) -> None:
    """The markdown beside each result is its JSON rendered (``render_report``, or ``render_selection`` for a
    selection report): re-rendering changes nothing."""
    out = json.loads(path.read_text())
    render = render_selection if out.get("kind") == "selection" else render_report
    assert path.with_suffix(".md").read_text() == render(out)


def test_every_card_table_names_a_shipped_result() -> None:
    for card in CARDS:
        for m in MARKER.finditer(card.read_text()):
            assert (EVAL / f"{m['spec'].split()[1]}.json").is_file(), m["spec"]


def test_the_selection_beside_table_judges_the_same_ranking_on_each_protocols_verdicts(
    tmp_path: Path,
) -> None:
    out = json.loads((EVAL / "selection.json").read_text())
    out["per_hand"] = {"allegro": out["per_hand"]["allegro"]}
    r = out["per_hand"]["allegro"]
    r.pop("beside", None)
    (tmp_path / "sel.json").write_text(json.dumps(out))
    with pytest.raises(ConfigError, match="no protocol beside strict"):
        render_table("selection_beside sel", tmp_path)
    lenient = json.loads(json.dumps({k: r[k] for k in ("methods", "ceiling_top1")}))
    lenient["methods"]["all candidates / learned"].update(top1=1.0, top1_successes=r["objects"])
    r["beside"] = {"paper": lenient}
    out["protocol_versions"]["paper"] = PROTOCOL_VERSIONS["paper"]
    (tmp_path / "sel.json").write_text(json.dumps(out))
    lines = render_table("selection_beside sel", tmp_path).splitlines()
    assert len(lines) == 4  # header, rule, strict, paper
    strict, paper = lines[2].split(" | "), lines[3].split(" | ")
    assert (
        strict[1] == f"strict/{out['protocol_versions']['strict']}"
        and paper[1] == f"paper/{PROTOCOL_VERSIONS['paper']}"
    )
    assert paper[2].startswith("100.0 %") and strict[2].startswith(
        f"{100 * r['methods']['all candidates / learned']['top1']:.1f} %"
    )
    assert strict[3:] == paper[3:]  # the other rankers' verdicts were left as strict's

    # a checkpoint without a score: the analytic rankers only
    for judged in (r, r["beside"]["paper"]):
        judged["methods"] = {k: v for k, v in judged["methods"].items() if "learned" not in k}
    (tmp_path / "sel.json").write_text(json.dumps(out))
    lines = render_table("selection_beside sel", tmp_path).splitlines()
    assert "learned" not in lines[0] and "Ferrari–Canny ε" in lines[0] and len(lines) == 4
    assert lines[2].split(" | ")[2:] == strict[3:]


def test_the_adapt_table_has_a_row_per_run_with_its_choice_and_figures() -> None:
    runs = ["robotiq3f", "robotiq_3finger", "allegro"]
    lines = render_table("adapt " + " ".join(f"adapt/{r}" for r in runs), EVAL).splitlines()
    assert len(lines) == 2 + len(runs)
    for line, name in zip(lines[2:], runs):
        out = json.loads((EVAL / "adapt" / f"{name}.json").read_text())
        c, m = out["stages"]["choice"], out["evaluation"]["methods"]
        cells = [x.strip() for x in line.strip("|").split("|")]
        assert cells[0].startswith(out["hand"]) and cells[3] == c["kept"]
        assert cells[2].startswith(f"{c['finetuned']} vs {c['base']} of {c['poses']}")
        assert cells[6] == cells[4 if c["kept"] == "base" else 5]  # "after" is the kept checkpoint's
        assert cells[4].startswith(f"{100 * m['before']['rate']:.1f} %")
        assert out["protocol"] == "strict" and out["protocol_version"] >= 3


def test_the_loo_table_has_a_row_per_hand_from_its_reports_checkpoints() -> None:
    """A left-out report's first column is the checkpoint trained without the hand (whose hash list lacks it),
    its second the one trained on everything; a one-checkpoint report has nothing to compare."""
    names = sorted(p.stem for p in EVAL.glob("loo_*.json"))
    assert {"loo_allegro", "loo_barrett", "loo_shadowhand"} <= set(names)
    lines = render_table("loo " + " ".join(names), EVAL).splitlines()
    reports = [json.loads((EVAL / f"{n}.json").read_text()) for n in names]
    hands = [(out, h) for out in reports for h in out["hands"]]
    assert len(lines) == 2 + len(hands)
    for line, (out, hand) in zip(lines[2:], hands):
        cells = [x.strip() for x in line.strip("|").split("|")]
        info, ph = out["hands"][hand], out["per_hand"][hand]["proposal"]
        first, *rest = [c["name"] for c in out["checkpoints"]]
        assert not info["trained_on"][first]  # the left-out checkpoint never saw the hand (or its twin)
        assert cells[1] == str(info["dof"])
        assert cells[2].startswith(f"{100 * ph[first]['strict']['rate']:.1f} %")
        assert cells[5].startswith(f"{100 * ph['oracle']['strict']['rate']:.1f} %")
        if not rest:
            assert cells[3] == "(the same)"
        else:
            assert cells[3].startswith(f"{100 * ph[rest[0]]['strict']['rate']:.1f} %")
            assert info["trained_on"][rest[0]] == (":" not in hand), hand  # everything saw the twin only


def test_the_zeroshot_table_has_a_row_per_real_hand_and_pools_each_procedural_group() -> None:
    """On a shipped zero-shot report: a row per real hand with its own figures, then each group of procedural
    hands pooled over its poses, with the Wilson interval of the pooled count."""
    from machagrasp.evaluation._card import ZERO_SHOT_GROUPS
    from machagrasp.stats import wilson_interval

    out = json.loads((EVAL / "zeroshot_canonical.json").read_text())
    lines = render_table("zeroshot zeroshot_canonical", EVAL).splitlines()[2:]
    first = out["checkpoints"][0]["name"]
    real = [h for h in out["per_hand"] if ":" in h]
    assert len(lines) == len(real) + 2  # the reversed and the plain fresh hands (no jaws in this report)
    for line, hand in zip(lines, real):
        cells = [x.strip() for x in line.strip("|").split("|")]
        r = out["per_hand"][hand]["proposal"][first]["strict"]
        assert cells[1] == str(r["n"]) and cells[2].startswith(f"{100 * r['rate']:.1f} %")
    plain = [h for h in out["per_hand"] if h.startswith("proc_") and not h.startswith("proc_jaw_")]
    rs = [out["per_hand"][h]["proposal"]["oracle"]["strict"] for h in plain]
    k, n = sum(r["successes"] for r in rs), sum(r["n"] for r in rs)
    lo, hi = wilson_interval(k, n)
    cells = [x.strip() for x in lines[-1].strip("|").split("|")]
    assert cells[0].startswith(f"{len(plain)} {ZERO_SHOT_GROUPS[2][1]}")
    assert cells[-1] == f"{100 * k / n:.1f} % [{100 * lo:.0f}–{100 * hi:.0f}]"


@pytest.mark.parametrize("hand", ["allegro", "barrett", "shadowhand"])
def test_a_left_out_selection_report_was_made_without_the_hand_or_its_twin(hand: str) -> None:
    """``make loo-select``: the report's checkpoint lists the URDF of every hand it was trained on; neither the
    real hand it judged nor its bundled twin is among them, every other training hand is, and nothing else
    went in but the any-hand set's procedural hands. The card's row for the hand is this report's."""
    from machagrasp.data import read_manifest
    from machagrasp.hand import load_hand
    from machagrasp.paths import shared_assets, static_assets

    out = json.loads((EVAL / f"selection_loo_{hand}.json").read_text())
    assert list(out["per_hand"]) == [f"shared:{hand}"]
    used, names = set(out["checkpoint_hand_hashes"]), out["checkpoint_hands"]
    assert hand not in names and load_hand(hand).urdf_hash not in used
    others = {h for h in ("shadowhand", "allegro", "barrett") if h != hand}
    assert {load_hand(h).urdf_hash for h in others} <= used
    data = static_assets() / "data"
    known = {h["urdf_hash"] for d in ("train", "anyhand") for h in read_manifest(data / d)["hands"]}
    assert used <= known and len(used) >= 500
    if shared_assets() is not None:
        assert load_hand(f"shared:{hand}").urdf_hash not in used
    row = next(
        r
        for r in render_table(
            "loo_selection selection_zeroshot "
            + " ".join(f"selection_loo_{h}" for h in ("allegro", "barrett", "shadowhand")),
            EVAL,
        ).splitlines()
        if r.startswith(f"| shared:{hand} |")
    )
    top1 = out["per_hand"][f"shared:{hand}"]["methods"]["all candidates / epsilon"]["top1"]
    assert row.split(" | ")[2].startswith(f"{100 * top1:.1f} %")
