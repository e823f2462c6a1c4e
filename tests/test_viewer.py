"""The grasp explorer end to end: one viewer server, driven from headless Chromium (Playwright).

The models are tiny untrained checkpoints written to a temporary folder (the tests check the wiring, not
grasp quality), loaded through the same ``--checkpoint`` / ``--compare`` path the command line uses.
The module starts one server (and later the latency benchmark's, ``machagrasp-viewer --bench``, after the
first has stopped), never two at once. Screenshots go to ``test-artifacts/``. The path policy and the
archive checks are also tested without a browser (last in the file).
"""

from __future__ import annotations

import io
import json
import re
import shutil
import socket
import subprocess
import sys
import time
import tomllib
import urllib.request
import warnings
import zipfile
from collections.abc import Callable, Iterator
from pathlib import Path

import mujoco
import numpy as np
import pytest

from app import LAYOUT_OVERLAID, LAYOUT_SIDE, MODE_LIVE, MODE_MANUAL, GraspViewer, ViewerConfig
from app._access import PathPolicy
from app._archive import ArchiveLimits, unpack_hand_archive
from app._loading import load_hand_spec, load_object_spec
from app._panels import set_value
from app.bench import WsClient, figure_lines, free_port, measure_drag_load
from app.main import main as viewer_main
from machagrasp.errors import (
    ConfigError,
    HandArchiveError,
    MachaGraspError,
    PathNotAllowedError,
    UnsafeArchiveError,
)
from machagrasp.hand import bundled_hands, load_hand
from machagrasp.sim import PROTOCOL_VERSIONS, build_scene

MAX_UPLOAD_MB = 2.0
"""The test server's upload cap (small, so that an oversize upload is cheap to send)."""

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--enable-unsafe-swiftshader",
    "--use-gl=swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
SMALL = {"width": 720, "height": 540}
LARGE = {"width": 1280, "height": 800}
ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "test-artifacts"

needs_browser = pytest.mark.skipif(
    not CHROMIUM.exists(), reason="Debian's chromium (/usr/bin/chromium) is absent"
)
pytestmark = [pytest.mark.browser]


def wait_for(cond: Callable[[], bool], timeout: float = 20.0, what: str = "condition") -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")


@pytest.fixture(scope="module")
def viewer(checkpoints: tuple[Path, Path], tmp_path_factory: pytest.TempPathFactory) -> Iterator[GraspViewer]:
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium (/usr/bin/chromium) is absent")
    kal, mse = checkpoints
    v = GraspViewer(
        ViewerConfig(
            hand="robotiq3f.urdf",
            object="box",
            checkpoint=kal,
            compare=mse,
            port=free_port(),
            max_upload_mb=MAX_UPLOAD_MB,
            gallery_size=3,
            adapt_dir=tmp_path_factory.mktemp("adapt"),
        )
    )
    yield v
    v.stop()


@pytest.fixture(scope="module")
def browser() -> Iterator[object]:
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium (/usr/bin/chromium) is absent")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield b
        b.close()


class Page:
    """A browser tab on the viewer, recording console errors."""

    def __init__(self, browser: object, url: str) -> None:
        self.errors: list[str] = []
        # A small viewport: software WebGL renders every frame on the CPU (a 1100x800 frame took ~0.5 s on
        # this loaded 2-core machine and starved every page interaction; 720x540 takes ~30 ms).
        self.page = browser.new_page(viewport=SMALL)  # type: ignore[attr-defined]
        self.page.set_default_timeout(60_000)  # software WebGL on a CPU shared with other jobs is slow
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(f"pageerror: {e}"))
        try:
            self.page.goto(url, wait_until="domcontentloaded")
            self.page.get_by_text("Run hold test").first.wait_for(timeout=90_000)
        except Exception:
            self.page.close()  # no half-open tab left connected to the server
            raise
        # The first frames compile shaders and build the scene (seconds each): wait until frames are quick. On a
        # machine loaded by other jobs software WebGL may never get there; the page still works, only slowly.
        try:
            wait_for(lambda: self.frame_ms() < 250.0, timeout=40.0, what="the page to render smoothly")
        except AssertionError as e:
            warnings.warn(f"{e} (a loaded CPU); going on", stacklevel=1)

    def frame_ms(self) -> float:
        """Mean time of the next 5 animation frames, ms."""
        return float(
            self.page.evaluate(
                "new Promise(r => { const t0 = performance.now(); let n = 0;"
                " const f = () => (++n < 5 ? requestAnimationFrame(f) : r((performance.now() - t0) / 5));"
                " requestAnimationFrame(f); })"
            )
        )

    def button(self, label: str) -> object:
        return self.page.get_by_role("button", name=label).first

    def text(self) -> str:
        """The page's whole text (one round trip; cheaper than many locator queries)."""
        return str(self.page.evaluate("document.body.innerText"))

    def count(self, selector: str) -> int:
        return int(self.page.evaluate(f"document.querySelectorAll({selector!r}).length"))

    def upload(self, index: int, name: str, data: bytes, mime: str = "application/zip") -> None:
        """Choose a file for the ``index``-th upload button (0: object mesh, 1: zipped hand)."""
        self.page.locator("input[type=file]").nth(index).set_input_files(
            files=[{"name": name, "mimeType": mime, "buffer": data}]
        )

    def download(self, label: str, timeout: float = 60.0) -> bytes:
        """Click the button ``label`` and return the file the viewer sends."""
        with self.page.expect_download(timeout=timeout * 1000) as info:
            self.button(label).click()  # type: ignore[attr-defined]
        return Path(info.value.path()).read_bytes()

    def open_folder(self, title: str, inner: str) -> None:
        """Expand the folder ``title`` unless the button ``inner`` inside it is already visible."""
        if not self.button(inner).is_visible():  # type: ignore[attr-defined]
            self.page.get_by_text(title).first.click()
        self.button(inner).wait_for(state="visible", timeout=20_000)  # type: ignore[attr-defined]

    def click_id(self, uuid: str) -> None:
        """Click the widget whose DOM id is a viser handle's uuid (checkboxes)."""
        self.page.locator(f"[id='{uuid}']").click()


@pytest.fixture(scope="module")
def tab(browser: object, viewer: GraspViewer) -> Iterator[Page]:
    t = Page(browser, viewer.url)
    yield t
    if not t.page.is_closed():
        t.page.close()


# ---------------------------------------------------------------------------------------------------------
@needs_browser
def test_page_loads_without_console_errors(tab: Page, viewer: GraspViewer) -> None:
    assert tab.errors == []
    assert len(viewer.server.get_clients()) >= 1
    # The CLI's bundled-name form resolved to the bundled hand; both checkpoints loaded from files.
    assert viewer.hand.name == "robotiq3f" and viewer.hand.dof == 11
    assert [s.label for s in viewer.slots.values()] == ["KAL", "MSE"]


@needs_browser
def test_panels_exist(tab: Page) -> None:
    text = tab.text()
    panels = ("Hand & object", "Hand analysis", "Wrist", "Model", "Eigengrasps", "Compare", "Hold test")
    panels += ("Grasp gallery", "Adapt to this hand", "Export", "KAL weights")
    buttons = ("Next proposal", "Reset wrist", "Predict now", "Run hold test", "Load hand from path")
    buttons += ("Fill gallery", "Grasp as JSON", "MuJoCo scene (MJCF)", "Gallery as .npz", "Copy as Python")
    widgets = ("Hand", "Object", "Upload object mesh", "Upload hand", "Mode", "Show compare hand", "Layout")
    widgets += ("Draw the analysis", "Proposals", "Only successes")
    for label in (*panels, *buttons, *widgets, *(f"a{k}" for k in range(1, 10))):
        assert label in text, label
    assert "finger_A_joint_1" in text  # the joint-angle read-out
    assert "approach axis" in text and "| flex |" not in text  # the analysis, rendered as a table
    assert tab.count("input[type=file]") == 2  # the object and the hand upload buttons
    # 9 amplitude sliders + the playback frame slider; robotiq3f has 11 DoF, so all 9 are enabled.
    assert tab.count("[role=slider]") == 10
    assert tab.count("[role=slider][aria-disabled=true]") == 1  # only the frame slider (no hold test yet)


@needs_browser
def test_amplitude_slider_drives_the_hand(tab: Page, viewer: GraspViewer) -> None:
    q0 = viewer.q()
    thumb = tab.page.locator("[role=slider]").first
    thumb.focus()
    thumb.press("End")  # a1 -> its maximum (+3)
    wait_for(lambda: abs(viewer.amplitudes()[0] - 3.0) < 1e-6, what="a1 = 3 on the server")
    assert viewer.mode == MODE_MANUAL  # dragging a slider takes the hand over from the model
    q1 = viewer.q()
    assert not np.allclose(q0, q1)
    assert np.all(q1 >= viewer.hand.lower - 1e-9) and np.all(q1 <= viewer.hand.upper + 1e-9)
    # The same decode the library does: the server's joint state is the model's articulation for a.
    slot = viewer.slots["primary"]
    assert slot.predictor is not None
    expected = np.asarray(slot.predictor.decode(viewer.hand, viewer.amplitudes()[None]))[0]
    assert np.allclose(q1, expected, atol=1e-6)


@needs_browser
def test_wrist_move_triggers_prediction(tab: Page, viewer: GraspViewer) -> None:
    viewer.set_mode(MODE_LIVE)
    assert viewer.wait_idle()
    n0, T0 = viewer.n_predictions, viewer.T_object_wrist
    tab.button("Next proposal").click()  # type: ignore[attr-defined]
    wait_for(lambda: viewer.n_predictions >= n0 + 2, what="a prediction for both hands")
    assert viewer.wait_idle()
    assert not np.allclose(viewer.T_object_wrist, T0)
    # Live mode: the model's amplitudes flowed into the sliders (rounded to the slider step).
    a = viewer.amplitudes()
    assert float(viewer.panels.eigengrasps.sliders[0].value) == pytest.approx(
        float(np.clip(a[0], -3, 3)), abs=0.006
    )
    assert viewer.latencies_ms[-1] < 1000.0
    # The panel shows each model's time in this update and the latency.
    wait_for(lambda: "Last update:" in tab.text(), what="the timing line")
    timing = str(viewer.panels.model.timing.content)
    assert re.search(r"KAL \d+\.\d ms \(network", timing) and re.search(r"MSE \d+\.\d ms", timing), timing
    assert "main hand sent" in timing


@needs_browser
def test_hold_test_shows_result(tab: Page, viewer: GraspViewer) -> None:
    tab.button("Run hold test").click()  # type: ignore[attr-defined]
    wait_for(lambda: len(viewer.hold_outcomes) == 2, timeout=90.0, what="two hold-test outcomes")
    for o in viewer.hold_outcomes:
        assert o.result is not None, o.error
    wait_for(lambda: "PASS" in tab.text() or "FAIL" in tab.text(), what="the verdict in the panel")
    text = tab.text()
    assert "reason" in text and "+x" in text  # verdict, reason and the per-direction table
    # Playback of the recorded motion (where the test got past the placement check and recorded frames).
    recorded = [o for o in viewer.hold_outcomes if o.result is not None and o.result.trajectory]
    if recorded:
        viewer.play(recorded[0].task.slot, wait=True, fps=500.0)
        obj = viewer.scene.object_drawing
        assert obj is not None and np.allclose(obj.root.position, 0.0)  # back at rest afterwards


@needs_browser
def test_hold_test_protocol_selector_runs_the_anchors_checks(tab: Page, viewer: GraspViewer) -> None:
    assert "Protocol" in tab.text()
    for protocol in ("paper", "dro"):
        outcomes = viewer.run_hold_test(wait=True, timeout=120.0, protocol=protocol)
        assert outcomes and all(o.result is not None and o.result.protocol == protocol for o in outcomes)
        assert all(o.result is not None and o.result.protocol_version >= 1 for o in outcomes)
    wait_for(lambda: f"dro/{PROTOCOL_VERSIONS['dro']}" in tab.text(), what="the protocol and its version")
    wait_for(lambda: "distance from the start (mm)" in tab.text(), what="DRO's push sequence in the panel")
    with pytest.raises(MachaGraspError, match="unknown hold-test protocol"):
        viewer.run_hold_test(wait=True, protocol="lenient")


@needs_browser
def test_screenshot_is_saved(tab: Page, viewer: GraspViewer) -> None:
    ARTIFACTS.mkdir(exist_ok=True)
    page_png = ARTIFACTS / "viewer_page.png"
    tab.page.set_viewport_size(LARGE)
    try:
        time.sleep(1.5)
        tab.page.screenshot(path=str(page_png))
    finally:
        tab.page.set_viewport_size(SMALL)
    assert page_png.is_file() and page_png.stat().st_size > 10_000
    # viser's own capture of the 3D view; software WebGL on a loaded 2-core machine may not deliver a
    # frame in time, which is the browser's problem, not the viewer's: warn, don't fail.
    try:
        render = viewer.screenshot(ARTIFACTS / "viewer_render.jpg", height=480, width=640, timeout=30.0)
    except TimeoutError as e:
        warnings.warn(f"get_render gave no frame: {e}", stacklevel=1)
    else:
        assert render.is_file() and render.stat().st_size > 5_000


@needs_browser
def test_kal_colours_primitives_layout_and_hand_switch(tab: Page, viewer: GraspViewer) -> None:
    drawing = viewer.slots["primary"].drawing
    assert drawing is not None
    finger = next(i for i, hs in enumerate(drawing.visuals) if i > 0 and hs)
    plain = tuple(drawing.visuals[finger][0].color)
    set_value(viewer.panels.kal.enabled, True)
    assert tuple(drawing.visuals[finger][0].color) != plain
    assert "KAL weight" in str(viewer.panels.kal.legend.content)
    set_value(viewer.panels.kal.enabled, False)
    assert tuple(drawing.visuals[finger][0].color) == plain

    set_value(viewer.panels.hand_object.show_primitives, True)
    assert all(p.visible for p in drawing.primitives if p is not None)
    set_value(viewer.panels.hand_object.show_primitives, False)

    viewer.set_compare(layout=LAYOUT_SIDE)
    cmp = viewer.slots["compare"].drawing
    assert cmp is not None
    assert float(cmp.root.position[1] - drawing.root.position[1]) > 0.2  # beside, on its own object copy
    viewer.set_compare(layout=LAYOUT_OVERLAID)
    assert np.allclose(cmp.root.position, drawing.root.position)

    # Barrett has 8 DoF: the 9th amplitude slider is disabled (in the browser too), the read-out follows.
    viewer.load_hand("barrett")
    assert viewer.wait_idle()
    assert [s.disabled for s in viewer.panels.eigengrasps.sliders] == [False] * 8 + [True]
    wait_for(lambda: tab.count("[role=slider][aria-disabled=true]") == 2, what="a9 disabled in the page")
    wait_for(lambda: "j11" in tab.text(), what="barrett's joints in the read-out")
    viewer.load_hand("robotiq3f")
    assert viewer.wait_idle() and viewer.hand.dof == 11


def large_screenshot(tab: Page, path: Path) -> None:
    path.parent.mkdir(exist_ok=True)
    tab.page.set_viewport_size(LARGE)
    try:
        time.sleep(1.5)
        tab.page.screenshot(path=str(path))
    finally:
        tab.page.set_viewport_size(SMALL)
    assert path.stat().st_size > 10_000


@needs_browser
def test_gallery_fills_ranks_and_steps(tab: Page, viewer: GraspViewer) -> None:
    assert int(viewer.panels.gallery.size.value) == 3  # --gallery-size
    tab.button("Fill gallery").click()  # type: ignore[attr-defined]
    wait_for(
        lambda: len(viewer.gallery) == 3 and not viewer.gallery_jobs.busy, timeout=120.0, what="3 grasps"
    )
    grasps = viewer.gallery
    assert all(g.result is not None and g.result.protocol == "strict" for g in grasps)
    assert all(g.model == "KAL" and g.hand is viewer.hand for g in grasps)
    ok = [g.success for g in grasps]
    assert ok == sorted(ok, reverse=True)  # successes first (then by margin, failures by contacts)
    wait_for(lambda: "3 grasps" in tab.text(), what="the gallery's summary in the panel")
    rows = [str(b.label) for b in viewer.panels.gallery.rows]
    assert [r.split(".")[0] for r in rows] == ["1", "2", "3"]
    assert all(
        ("✓ holds" in r) == g.success and f"{g.result.contact_count} contacts" in r
        for r, g in zip(rows, grasps)
    )  # type: ignore[union-attr]
    # Click the second row: its wrist pose and articulation are in the scene, and its verdict in the panel.
    tab.page.get_by_role("button", name=re.compile(r"(^|\s)2\. [✓✗]")).click()
    wait_for(lambda: viewer.grasp_gallery.selected is grasps[1], what="row 2 shown")
    assert np.array_equal(viewer.q(), grasps[1].q) and np.array_equal(
        viewer.T_object_wrist, grasps[1].T_object_wrist
    )
    assert str(viewer.panels.gallery.rows[1].label).startswith("▶ 2.")
    gizmo = viewer.scene.gizmo
    assert np.allclose(gizmo.position, grasps[1].T_object_wrist[:3, 3])
    # Keys step through the list: J down, K up.
    tab.page.keyboard.press("j")
    wait_for(lambda: viewer.grasp_gallery.selected is grasps[2], what="J: the next row")
    tab.page.keyboard.press("k")
    tab.page.keyboard.press("k")
    wait_for(lambda: viewer.grasp_gallery.selected is grasps[0], what="K K: the first row")
    # Only successes.
    tab.click_id(viewer.panels.gallery.only_successes._impl.uuid)
    wait_for(lambda: len(viewer.panels.gallery.rows) == sum(ok), what="only the successes listed")
    tab.click_id(viewer.panels.gallery.only_successes._impl.uuid)
    wait_for(lambda: len(viewer.panels.gallery.rows) == 3, what="every grasp listed again")
    large_screenshot(tab, ARTIFACTS / "viewer_gallery.png")


@needs_browser
def test_export_json_mjcf_gallery_and_python(tab: Page, viewer: GraspViewer, tmp_path: Path) -> None:
    g = viewer.grasp_gallery.selected
    assert g is not None and g.result is not None  # the gallery row shown by the previous test
    rec = json.loads(tab.download("Grasp as JSON"))
    assert (
        rec["hand"]["urdf_hash"] == viewer.hand.urdf_hash
        and rec["object"]["object_id"] == viewer.obj.object_id
    )
    assert [rec["q"][n] for n in viewer.hand.dof_names] == viewer.q().tolist()
    assert np.array_equal(rec["T_object_wrist"]["matrix"], viewer.T_object_wrist)
    assert (
        rec["hold"]["protocol"] == "strict" and rec["hold"]["protocol_version"] == g.result.protocol_version
    )
    assert rec["hold"]["success"] == g.result.success and rec["model"] == "KAL"
    # MJCF: MuJoCo opens the downloaded file on its own, and its keyframe is the grasp.
    xml = tmp_path / "grasp.xml"
    xml.write_bytes(tab.download("MuJoCo scene (MJCF)"))
    m = mujoco.MjModel.from_xml_path(str(xml))
    sc = build_scene(viewer.hand, viewer.obj)
    assert m.nkey == 1 and np.array_equal(m.key_qpos[0][sc.dof_qpos], viewer.q())
    assert np.array_equal(m.key_qpos[0][sc.root_qpos : sc.root_qpos + 3], viewer.T_object_wrist[:3, 3])
    z = np.load(io.BytesIO(tab.download("Gallery as .npz")), allow_pickle=False)
    assert np.array_equal(z["q"], np.stack([x.q for x in viewer.gallery])) and z[
        "dof_names"
    ].tolist() == list(viewer.hand.dof_names)
    # Copy as Python: the snippet in the page rebuilds the grasp with the public API.
    tab.button("Copy as Python").click()  # type: ignore[attr-defined]
    box = tab.page.locator("textarea[readonly]")
    box.wait_for(timeout=20_000)
    assert tab.page.get_by_role("button", name="Copy to clipboard").count() == 1
    ns: dict[str, object] = {}
    exec(compile(box.input_value(), "grasp.py", "exec"), ns)
    assert np.array_equal(ns["q"], viewer.q()) and np.array_equal(ns["T_object_wrist"], viewer.T_object_wrist)  # type: ignore[arg-type]
    assert np.allclose(ns["predicted"], viewer.q(), atol=1e-5)  # type: ignore[arg-type]
    assert ns["result"].success == g.result.success and ns["result"].reason == g.result.reason  # type: ignore[attr-defined]
    assert tab.errors == []


def hand_colours(viewer: GraspViewer) -> list[list[tuple[int, ...]]]:
    """The main hand's colour of every drawn visual, link by link."""
    drawing = viewer.slots["primary"].drawing
    assert drawing is not None
    return [[tuple(int(c) for c in h.color) for h in hs] for hs in drawing.visuals]


def no_score_shown(tab: Page, viewer: GraspViewer) -> bool:
    """Nothing of a success score is on screen: no P(hold) in the panels or the gallery, own colours."""
    drawing, m = viewer.slots["primary"].drawing, viewer.panels.model
    assert drawing is not None
    own = [[tuple(c) for c in cs] for cs in drawing.visual_colors]
    return (
        viewer.slots["primary"].success is None
        and str(m.success.content) == ""
        and not m.success_colour.visible
        and hand_colours(viewer) == own
        and all("P(hold)" not in str(b.label) for b in viewer.panels.gallery.rows)
        and "P(hold)" not in tab.text()
    )


@needs_browser
def test_a_success_score_ranks_the_gallery_and_colours_the_dragged_hand(
    tab: Page, viewer: GraspViewer, checkpoints: tuple[Path, Path], scored_checkpoint: Path
) -> None:
    """A main model with a success score: the gallery lists the score's picks by P(hold), each row with its
    probability beside its hold test; a drag shows the best-scored of its hypotheses, its P(hold) in the
    panel and as the hand's colour. A model without a score shows none of it."""
    from app._hand_drawing import success_color
    from machagrasp.selection import score_hypotheses

    set_value(viewer.panels.kal.enabled, False)
    viewer.set_mode(MODE_LIVE)
    viewer.next_proposal()
    assert viewer.wait_idle() and no_score_shown(tab, viewer)  # the KAL checkpoint has no score
    viewer.load_checkpoint(scored_checkpoint)
    assert viewer.wait_idle()
    try:
        model = viewer.slots["primary"].predictor
        assert model is not None and model.n_hypotheses == 2  # type: ignore[attr-defined]
        grasps = viewer.fill_gallery(3, wait=True, timeout=180.0)
        p = [float(g.extra["probability"]) for g in grasps]
        assert len(grasps) == 3 and p == sorted(p, reverse=True) and all(0.0 <= x <= 1.0 for x in p)
        assert all(g.result is not None and g.result.protocol == "strict" for g in grasps)
        rows = [str(b.label) for b in viewer.panels.gallery.rows]
        for i, (r, g) in enumerate(zip(rows, grasps, strict=True)):
            assert r.startswith(f"{i + 1}. P(hold) {g.extra['probability']:.2f} · "), r
            assert ("✓ holds" in r) == g.success and f"{g.result.contact_count} contacts" in r  # type: ignore[union-attr]
        wait_for(lambda: "3 grasps ranked by P(hold), 3 hold-tested" in tab.text(), what="the ranked summary")
        client = WsClient(viewer.url)  # the wrist dragged as a browser tab drags it
        try:
            shown = []
            for step in range(2):
                T = viewer.T_object_wrist.copy()
                T[:3, 3] += np.array([0.01, -0.005, 0.005]) * (step + 1)
                client.drag(T)
                wait_for(
                    lambda T=T: np.allclose(viewer.T_object_wrist, T, atol=1e-6), what="the dragged pose"
                )
                assert viewer.wait_idle()
                s = viewer.slots["primary"].success
                assert s is not None
                sh = score_hypotheses(model, viewer.hand, viewer.obj, viewer.T_object_wrist)
                b = int(sh.best[0])
                assert np.allclose(viewer.q(), sh.q[0, b]) and s.probability == pytest.approx(
                    sh.probability[0, b]
                )
                assert f"**P(hold): {s.probability:.2f}**" in str(viewer.panels.model.success.content)
                colour = success_color(s.probability)
                assert all(c == colour for cs in hand_colours(viewer) for c in cs)
                shown.append((s.probability, colour))
        finally:
            client.close()
        assert shown[0][0] != shown[1][0]  # a new pose, a new P(hold)
        wait_for(lambda: "P(hold):" in tab.text(), what="P(hold) in the Model panel")
        assert viewer.panels.model.success_colour.visible
        large_screenshot(tab, ARTIFACTS / "viewer_success_score.png")
        set_value(viewer.panels.model.success_colour, False)  # off: the hand's own materials
        assert all(c != shown[1][1] for cs in hand_colours(viewer) for c in cs)
        set_value(viewer.panels.model.success_colour, True)
    finally:
        viewer.load_checkpoint(checkpoints[0])
        assert viewer.wait_idle()
    viewer.fill_gallery(2, wait=True, timeout=180.0)
    wait_for(lambda: no_score_shown(tab, viewer), what="no P(hold) with the KAL checkpoint again")


def zip_folder(folder: Path, prefix: str) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(folder.rglob("*")):
            if f.is_file():
                z.write(f, f"{prefix}/{f.relative_to(folder).as_posix()}")
    return buf.getvalue()


@needs_browser
def test_upload_zipped_hand_shows_its_analysis(tab: Page, viewer: GraspViewer, shared_dir: Path) -> None:
    folder: Path | None = None
    try:
        data = zip_folder(shared_dir / "hands" / "barrett", "barrett")  # the real Barrett: meshes and <mimic>
        tab.upload(1, "barrett.zip", data)
        wait_for(
            lambda: viewer.state.origin is not None and viewer.state.origin.kind == "upload",
            timeout=60.0,
            what="the uploaded hand",
        )
        origin = viewer.state.origin
        assert origin is not None and origin.upload is not None and viewer.hand.name == "barrett"
        folder = origin.upload.folder
        assert folder.is_dir() and (folder.stat().st_mode & 0o777) == 0o700
        assert all(
            g.mesh_path is None or g.mesh_path.is_relative_to(folder.resolve())
            for lk in viewer.hand.links
            for g in lk.collisions
        )
        wait_for(lambda: "uploaded (barrett.zip)" in tab.text(), what="the status line")
        text = tab.text()
        assert f"palm {viewer.hand.palm_link}" in text.replace("`", "") and "approach axis" in text
        for name, role in zip(viewer.hand.dof_names, viewer.hand.roles):
            assert name in text and role in text
        assert "Unsure" in text
        # Draw the analysis: palm, approach axis, fingertips and one closing arrow per flex / spread DoF.
        tab.click_id(viewer.panels.analysis.show._impl.uuid)
        d = viewer.analysis_drawing
        wait_for(lambda: d is not None and d.visible and d.arrows is not None, what="the analysis drawn")
        assert d is not None and d.tips is not None and d.arrows is not None
        assert len(d.tips.points) == len(viewer.hand.fingertips)
        assert len(d.arrows.points) == sum(r in ("flex", "spread") for r in viewer.hand.roles)
        large_screenshot(tab, ARTIFACTS / "viewer_uploaded_hand.png")
        # Its overrides are offered as a download (an upload has no folder of its own on the server).
        tab.open_folder("Overrides (.hand.toml)", "Save .hand.toml")  # collapsed at first
        set_value(viewer.panels.analysis.closing, f"{viewer.hand.dof_names[1]}=-1")
        toml = tomllib.loads(tab.download("Save .hand.toml").decode())
        assert toml["closing"] == {viewer.hand.dof_names[1]: -1}
        assert int(viewer.hand.closing_direction[1]) == -1  # and applied
    finally:  # back to a bundled hand (also after a failure: the real meshes are slow in software WebGL)
        set_value(viewer.panels.analysis.show, False)
        viewer.load_hand("robotiq3f")
    assert folder is not None and not folder.exists()  # the upload's private folder is gone


def evil_zip(members: dict[str, bytes]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members.items():
            z.writestr(name, data)
    return buf.getvalue()


TINY_URDF = (
    b'<robot name="r"><link name="palm"><collision><geometry><mesh filename="MESH"/></geometry></collision>'
    b'</link><link name="f"><collision><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>'
    b'<joint name="j" type="revolute"><parent link="palm"/><child link="f"/><axis xyz="0 1 0"/>'
    b'<limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>'
)


@needs_browser
def test_malicious_uploads_are_refused(tab: Page, viewer: GraspViewer, tmp_path: Path) -> None:
    hand = viewer.hand
    traversal = evil_zip({"hand/../../evil.urdf": b"<robot/>", "hand/hand.urdf": b"<robot/>"})
    tab.upload(1, "traversal.zip", traversal)
    wait_for(lambda: "path traversal" in tab.text(), what="the traversal refused in the panel")
    bomb = evil_zip(
        {"hand/hand.urdf": TINY_URDF, "hand/zeros.stl": bytes(30_000_000)}
    )  # 30 MB of zeros, ~30 kB
    assert len(bomb) < 100_000
    tab.upload(1, "bomb.zip", bomb)
    wait_for(lambda: "zip bomb" in tab.text(), what="the bomb refused in the panel")
    outside = tmp_path / "secret.stl"
    shutil.copy(next((Path(bundled_hands()["barrett"]).parent / "meshes").glob("*.obj")), outside)
    escape = evil_zip({"hand/hand.urdf": TINY_URDF.replace(b"MESH", str(outside).encode())})
    tab.upload(1, "escape.zip", escape)
    wait_for(
        lambda: "must be a file inside the hand's folder" in tab.text(), what="the escaping mesh refused"
    )
    unpacked = Path(tempfile_dir()).glob("machagrasp-hand-*/hand")  # where the archive unpacks
    assert viewer.hand is hand and not any(unpacked)  # folders removed
    # Larger than the cap: refused from its announcement, before a byte is buffered.
    before = len(viewer.upload_guard.refused)
    tab.upload(1, "big.zip", bytes(int(MAX_UPLOAD_MB * 1e6) + 600_000))
    wait_for(lambda: len(viewer.upload_guard.refused) > before, what="the oversize upload refused")
    wait_for(lambda: "more than the server accepts" in tab.text(), what="its error in the panel")
    # A client that announces a small file and sends more is dropped at the first part over.
    uuid = viewer.panels.hand_object.upload_hand._impl.uuid
    client = WsClient(viewer.url)
    try:
        client.send("FileTransferStartUpload", source_component_uuid=uuid, transfer_uuid="liar", filename="liar.zip",
                    mime_type="application/zip", part_count=2, size_bytes=1000)  # fmt: skip
        client.send(
            "FileTransferPart",
            source_component_uuid=uuid,
            transfer_uuid="liar",
            part_index=0,
            content=bytes(600_000),
        )
        wait_for(
            lambda: any("sent more bytes than it announced" in r for r in viewer.upload_guard.refused),
            what="the liar",
        )
    finally:
        client.close()
    states = viewer.server.gui._current_file_upload_states
    assert "liar" not in states and not states  # nothing of theirs is kept
    assert viewer.hand is hand
    with urllib.request.urlopen(viewer.url, timeout=10) as r:
        assert r.status == 200
    n0 = viewer.n_predictions
    tab.button("Next proposal").click()  # type: ignore[attr-defined]
    wait_for(lambda: viewer.n_predictions > n0, what="a prediction after the refusals")


@needs_browser
def test_overrides_are_saved_beside_a_urdf_loaded_from_a_path(
    tab: Page, viewer: GraspViewer, tmp_path: Path
) -> None:
    folder = tmp_path / "barrett"
    shutil.copytree(Path(bundled_hands()["barrett"]).parent, folder)
    (folder / "barrett.hand.toml").unlink(missing_ok=True)
    urdf = folder / "barrett.urdf"
    field = tab.page.locator("xpath=//label[normalize-space()='Hand URDF path']/following::input[1]")
    field.fill(str(urdf))
    wait_for(
        lambda: viewer.panels.hand_object.hand_path.value == str(urdf), what="the typed path on the server"
    )
    tab.button("Load hand from path").click()  # type: ignore[attr-defined]
    wait_for(
        lambda: "from a path" in str(viewer.panels.hand_object.status.content), what="the path hand installed"
    )
    assert viewer.hand.source == str(urdf)
    set_value(viewer.panels.analysis.lock, "j11=0.5")
    set_value(viewer.panels.analysis.approach, "0, 0.5, 1")
    tab.open_folder("Overrides (.hand.toml)", "Save .hand.toml")
    tab.button("Save .hand.toml").click()  # type: ignore[attr-defined]
    saved = folder / "barrett.hand.toml"
    wait_for(saved.is_file, what="barrett.hand.toml beside the URDF")
    assert tomllib.loads(saved.read_text()) == {"approach_axis": [0.0, 0.5, 1.0], "lock": {"j11": 0.5}}
    assert np.allclose(viewer.hand.approach_axis, np.array([0.0, 0.5, 1.0]) / np.sqrt(1.25))
    assert "approach axis *" in str(viewer.panels.analysis.summary.content)
    assert "j11" not in viewer.hand.dof_names and load_hand(urdf).dof == viewer.hand.dof == 7
    wait_for(lambda: "saved" in tab.text(), what="the saved note")
    viewer.load_hand("robotiq3f")


@needs_browser
def test_five_clients_dragging_at_once(viewer: GraspViewer) -> None:
    """Bounded load test on loopback: 5 websocket clients each dragging the wrist at 10 Hz for 3 s."""
    result = measure_drag_load(viewer, clients=5, hz=10.0, seconds=3.0)
    print(json.dumps(result))
    assert result["errors"] == [] and result["idle_after"]
    assert result["sent"] == 150 and 0 < result["applied"] <= result["sent"]
    assert result["last_pose_is_a_sent_one"]  # the newest pose won, no torn state
    assert result["p95_ms"] < 2000.0
    assert len(viewer.q()) == viewer.hand.dof and np.all(np.isfinite(viewer.q()))
    with urllib.request.urlopen(viewer.url, timeout=10) as r:
        assert r.status == 200


@needs_browser
def test_bad_upload_shows_error_and_server_keeps_serving(tab: Page, viewer: GraspViewer) -> None:
    obj_before = viewer.obj.object_id
    tab.upload(0, "broken.stl", b"solid nonsense\nthis is not a mesh", mime="model/stl")
    wait_for(lambda: "broken.stl:" in tab.text(), what="the upload error in the panel")
    assert viewer.obj.object_id == obj_before
    # Still serving: HTTP answers, and the GUI still drives the model.
    with urllib.request.urlopen(viewer.url, timeout=10) as r:
        assert r.status == 200
    n0 = viewer.n_predictions
    tab.button("Next proposal").click()  # type: ignore[attr-defined]
    wait_for(lambda: viewer.n_predictions > n0, what="a prediction after the bad upload")
    assert tab.errors == []


@needs_browser
def test_adapt_shows_its_progress_cancels_and_the_viewer_goes_on(
    tab: Page, viewer: GraspViewer, tmp_path: Path
) -> None:
    """ "Adapt to this hand" then Cancel, clicked in the page; the child is test_viewer_adapt's stand-in for
    ``machagrasp adapt`` (given the viewer's real command line), which reports progress and then waits."""
    from test_viewer_adapt import FAKE_ADAPT, _fake_command

    fake = tmp_path / "fake_adapt.py"
    fake.write_text(FAKE_ADAPT)
    viewer.adaptation.command = _fake_command(fake, "wait")
    a = viewer.panels.adapt
    tab.open_folder("Adapt to this hand", "Cancel adaptation")
    try:
        tab.button("Adapt to this hand").click()  # type: ignore[attr-defined]
        wait_for(lambda: "fine-tuning: 3/10 epochs" in tab.text(), what="the run's progress in the page")
        assert viewer.adaptation.job.busy and a.progress.visible and float(a.progress.value) > 0.0
        assert re.search(r"estimating…|~\d+ (s|min) left", tab.text())  # the ETA beside the progress
        cancel = tab.button("Cancel adaptation")
        assert cancel.is_enabled()  # type: ignore[attr-defined]
        large_screenshot(tab, ARTIFACTS / "viewer_adapt_running.png")
        cancel.click()  # type: ignore[attr-defined]
        wait_for(lambda: "cancelled after" in tab.text(), what="the cancelled state in the page")
    finally:
        viewer.cancel_adaptation()  # nothing left running whatever failed
    assert viewer.adaptation.job.state == "cancelled" and not viewer.adaptation.job.busy
    assert "resumes" in str(a.status.content) and not a.progress.visible
    wait_for(lambda: tab.button("Adapt to this hand").is_enabled(), what="the start button back")  # type: ignore[attr-defined]
    assert not cancel.is_enabled()  # type: ignore[attr-defined]
    # The viewer still answers the page: a wrist move gives both hands a new prediction.
    viewer.set_mode(MODE_LIVE)
    assert viewer.wait_idle()
    n0 = viewer.n_predictions
    tab.button("Next proposal").click()  # type: ignore[attr-defined]
    wait_for(lambda: viewer.n_predictions >= n0 + 2, what="a prediction after the cancel")
    assert tab.errors == []


@needs_browser
def test_second_tab_shares_the_server(browser: object, viewer: GraspViewer) -> None:
    second = Page(browser, viewer.url)
    try:
        wait_for(lambda: len(viewer.server.get_clients()) >= 2, what="two connected tabs")
        assert second.errors == []
    finally:
        second.page.close()


@needs_browser
def test_port_is_free_after_stop(tab: Page, viewer: GraspViewer) -> None:
    port = viewer.server.get_port()
    tab.page.close()  # the tab hangs up first, so no connection of the server's lingers in TIME_WAIT
    wait_for(lambda: len(viewer.server.get_clients()) == 0, what="the tab to disconnect")
    viewer.stop()
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as any server binds; fails while listening
        s.bind(("127.0.0.1", port))
        s.listen()


def test_update_latency_benchmark() -> None:
    """``machagrasp-viewer --bench`` in its own process, as a user runs it, so that its peak RSS is the
    server's alone (in the test process it would count every earlier test); runs after the browser tests'
    server has stopped (one server at a time)."""
    argv = [
        "--bench",
        "--n",
        "8",
        "--object",
        "box",
        "--warmup",
        "2",
        "--json",
        "--clients",
        "2",
        "--seconds",
        "1",
    ]
    code = "import sys; from app.main import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.run(
        [sys.executable, "-c", code, *argv], capture_output=True, text=True, timeout=300, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout.strip().splitlines()
    assert len(out) == 1, out  # the figures only: the server's banner goes to stderr
    result = json.loads(out[0])
    assert result["bench"] == "viewer" and result["n"] == 8
    assert result["predictions"] == 16 and result["compare_shown"]  # both hands, every move
    assert 0.0 < result["p50_ms"] <= result["p95_ms"] <= result["max_ms"]
    assert 0.0 < result["peak_rss_mb"] < 1500.0
    one, two = result["load"]  # the drag load test with 1 and with 2 websocket clients
    assert (one["clients"], two["clients"]) == (1, 2) and (one["sent"], two["sent"]) == (10, 20)
    assert all(
        x["errors"] == [] and 0 < x["applied"] <= x["sent"] and x["last_pose_is_a_sent_one"]
        for x in (one, two)
    )
    lines = figure_lines(result)
    assert f"p50 {result['p50_ms']} ms" in lines[1] and f"max {result['max_ms']} ms" in lines[1]
    assert f"server peak RSS {result['peak_rss_mb']} MB" in lines[2]
    assert lines[4].startswith("  2 client(s) dragging at 10 Hz") and f"p95 {two['p95_ms']} ms" in lines[4]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--object", "procedural:teapot:1"], "error: unknown procedural family 'teapot'"),
        (["--n", "0"], "error: need n >= 1 timed moves"),
    ],
)
def test_bench_bad_input_is_a_one_line_error(
    capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    assert viewer_main(["--bench", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith(message) and "Traceback" not in "".join(err)


# ---------------------------------------------------------------------------------------------------------
# Without a browser: which paths a visitor may name, and the archive checks
# ---------------------------------------------------------------------------------------------------------
def test_paths_are_off_beyond_loopback_unless_allowed(tmp_path: Path) -> None:
    inside_dir = tmp_path / "allowed"
    shutil.copytree(Path(bundled_hands()["barrett"]).parent, inside_dir / "barrett")
    urdf = inside_dir / "barrett" / "barrett.urdf"
    lan = PathPolicy.make("0.0.0.0", None)
    assert not lan.enabled and "off" in lan.describe()
    with pytest.raises(PathNotAllowedError, match="server-side paths are off"):
        load_hand_spec(str(urdf), policy=lan)
    with pytest.raises(PathNotAllowedError, match="server-side paths are off"):
        load_object_spec("/etc/hostname", policy=lan)
    hand, origin = load_hand_spec("allegro", policy=lan)  # bundled names and demo objects stay available
    assert origin.kind == "bundled" and hand.name == "allegro"
    assert load_object_spec("mug", policy=lan).name == "mug"
    assert load_object_spec("procedural:box:3", policy=lan).object_id == "procedural:box:3"
    # --allow-paths DIR: inside works (relative paths are relative to it), outside is refused, symlinks too.
    confined = PathPolicy.make("0.0.0.0", inside_dir)
    assert confined.enabled and load_hand_spec("barrett/barrett.urdf", policy=confined)[0].dof == 8
    with pytest.raises(PathNotAllowedError, match="outside the folder"):
        load_hand_spec(str(bundled_hands()["barrett"]), policy=confined)
    with pytest.raises(PathNotAllowedError, match="outside the folder"):
        load_hand_spec("../allowed/../../etc/passwd", policy=confined)
    (inside_dir / "link.urdf").symlink_to(bundled_hands()["allegro"])
    with pytest.raises(PathNotAllowedError, match="outside the folder"):
        load_hand_spec("link.urdf", policy=confined)
    with pytest.raises(PathNotAllowedError, match="outside the folder"):
        load_object_spec("mesh:$SHARED/objects/anything.stl", policy=confined)
    # A URDF inside whose meshes point outside (absolute, ../, or through a symlinked folder) is refused
    # before any mesh is read, with the same words whether the file outside exists or not.
    mesh = next((urdf.parent / "meshes").glob("*.obj"))
    outside = tmp_path / "outside.obj"
    shutil.copy(mesh, outside)
    for ref in (str(outside), "../../outside.obj", str(tmp_path / "missing.obj")):
        bad = inside_dir / "bad.urdf"
        bad.write_bytes(TINY_URDF.replace(b"MESH", ref.encode()))
        with pytest.raises(PathNotAllowedError, match="must be a file inside the hand's folder"):
            load_hand_spec("bad.urdf", policy=confined)
    with pytest.raises(MachaGraspError, match="not a folder"):
        PathPolicy.make("0.0.0.0", tmp_path / "nope")
    # Loopback without --allow-paths: the user's own machine, any path.
    assert load_hand_spec(str(urdf), policy=PathPolicy.make("127.0.0.1", None))[1].kind == "path"


def test_archive_checks(tmp_path: Path) -> None:
    limits = ArchiveLimits(max_bytes=1_000_000, max_unpacked_bytes=5_000_000, max_files=10)
    good = evil_zip(
        {"h/h.urdf": TINY_URDF.replace(b"MESH", b"m.stl"), "h/m.stl": b"solid x\nendsolid x\n", "h/": b""}
    )
    u = unpack_hand_archive(good, "good.zip", limits)
    try:
        assert u.urdf_in_archive == "h/h.urdf" and (u.folder / "h" / "m.stl").is_file()
    finally:
        u.remove()
    assert not u.folder.exists()
    cases: list[tuple[bytes, type[Exception], str]] = [
        (b"not a zip", HandArchiveError, "not a zip archive"),
        (evil_zip({"readme.txt": b"x"}), HandArchiveError, "no .urdf"),
        (evil_zip({"a/a.urdf": b"x", "b/b.urdf": b"y"}), HandArchiveError, "several URDF"),
        (
            evil_zip({f"f{i}.stl": b"x" for i in range(11)} | {"h.urdf": b"x"}),
            HandArchiveError,
            "members, more than",
        ),
        (evil_zip({"/abs/h.urdf": b"x"}), UnsafeArchiveError, "path traversal"),
        (evil_zip({"C:/h.urdf": b"x"}), UnsafeArchiveError, "path traversal"),
        (evil_zip({"..\\h.urdf": b"x"}), UnsafeArchiveError, "path traversal"),
        (evil_zip({"h.urdf": b"x", "big.bin": bytes(6_000_000)}), UnsafeArchiveError, "more than the 5 MB"),
        (bytes(1_000_001), HandArchiveError, "more than 1 MB"),
    ]
    link = zipfile.ZipInfo("h/link.stl")
    link.external_attr = 0o120777 << 16
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("h/h.urdf", b"x")
        z.writestr(link, "/etc/passwd")
    cases.append((buf.getvalue(), UnsafeArchiveError, "symbolic link"))
    for data, kind, words in cases:
        with pytest.raises(kind, match=re.escape(words)):
            unpack_hand_archive(data, "evil.zip", limits)
    # A header that lies about its size: caught while streaming, and nothing is left behind.
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("h/h.urdf", b"x")
        z.writestr("h/m.stl", bytes(200_000))
    raw = bytearray(buf.getvalue())
    for sig in (b"PK\x03\x04", b"PK\x01\x02"):  # shrink the declared size of h/m.stl in both headers
        at = raw.find(sig, raw.find(b"h/m.stl") - 60 if sig == b"PK\x03\x04" else 0)
        while at >= 0:
            name_len = int.from_bytes(raw[at + (26 if sig == b"PK\x03\x04" else 28) :][:2], "little")
            start = at + (30 if sig == b"PK\x03\x04" else 46)
            if bytes(raw[start : start + name_len]) == b"h/m.stl":
                off = 22 if sig == b"PK\x03\x04" else 24
                raw[at + off : at + off + 4] = (1000).to_bytes(4, "little")
            at = raw.find(sig, at + 4)
    before = set(Path(tempfile_dir()).glob("machagrasp-hand-*"))
    with pytest.raises((UnsafeArchiveError, HandArchiveError)):
        unpack_hand_archive(bytes(raw), "liar.zip", limits)
    assert set(Path(tempfile_dir()).glob("machagrasp-hand-*")) == before


def tempfile_dir() -> str:
    import tempfile

    return tempfile.gettempdir()


def test_unsure_lists_the_analysis_warnings() -> None:
    from types import SimpleNamespace

    from app._analysis import unsure_markdown

    warned = SimpleNamespace(
        warnings=(
            SimpleNamespace(
                subject="j12", message="the checks disagree on the sign", fix="[closing] j12 = 1"
            ),
        )
    )
    text = unsure_markdown(warned)  # type: ignore[arg-type]
    assert "`j12`: the checks disagree on the sign — set `[closing] j12 = 1`" in text
    assert "nothing" in unsure_markdown(SimpleNamespace(warnings=()))  # type: ignore[arg-type]
    assert "does not exist yet" in unsure_markdown(SimpleNamespace())  # type: ignore[arg-type]


def test_guard_reports_errors_of_gui_and_command_callbacks() -> None:
    """The gallery hotkeys (viser command events) go through the same guard as the buttons: the status line
    gets the error's own text and the triggering client a red notification."""
    from types import SimpleNamespace

    from app._errors import guard

    lines: list[str] = []
    notes: list[tuple[str, str]] = []
    client = SimpleNamespace(add_notification=lambda title, body, **kw: notes.append((title, body)))

    @guard(lines.append)
    def step(_: object) -> None:
        raise ConfigError("no gallery yet", fix="fill it first")

    step(SimpleNamespace(client=client))
    step(SimpleNamespace(client=None))  # no client: the status line only
    assert lines == [f"**Error:** {ConfigError('no gallery yet', fix='fill it first')}"] * 2
    assert notes == [("MachaGrasp", str(ConfigError("no gallery yet", fix="fill it first")))]
