"""The grasp explorer end to end: one viewer server, driven from headless Chromium (Playwright).

The models are tiny untrained checkpoints written to a temporary folder (the tests check the wiring, not
grasp quality), loaded through the same ``--checkpoint`` / ``--compare`` path the command line uses.
The module starts one server (and later the latency benchmark's, ``machagrasp-viewer --bench``, after the
first has stopped), never two at once. Screenshots go to ``test-artifacts/``.
"""

from __future__ import annotations

import json
import socket
import time
import urllib.request
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest

from app import LAYOUT_OVERLAID, LAYOUT_SIDE, MODE_LIVE, MODE_MANUAL, GraspViewer, ViewerConfig
from app._panels import set_value
from app.bench import figure_lines, free_port
from app.main import main as viewer_main
from machagrasp.errors import MachaGraspError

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
ARTIFACTS = Path(__file__).resolve().parent.parent / "test-artifacts"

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
def checkpoints(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    import torch

    from machagrasp.checkpoint import save_checkpoint
    from machagrasp.model import MachaGraspNet, ModelConfig

    root = tmp_path_factory.mktemp("ckpt")
    out = []
    for seed, name in ((0, "KAL"), (1, "MSE")):
        torch.manual_seed(seed)
        path = root / f"{name.lower()}.safetensors"
        save_checkpoint(
            path, MachaGraspNet(ModelConfig.cpu()), {"name": name, "loss": name.lower(), "n_points": 1024}
        )
        out.append(path)
    return out[0], out[1]


@pytest.fixture(scope="module")
def viewer(checkpoints: tuple[Path, Path]) -> Iterator[GraspViewer]:
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium (/usr/bin/chromium) is absent")
    kal, mse = checkpoints
    v = GraspViewer(
        ViewerConfig(hand="robotiq3f.urdf", object="box", checkpoint=kal, compare=mse, port=free_port())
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
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(f"pageerror: {e}"))
        self.page.goto(url, wait_until="domcontentloaded")
        self.page.get_by_text("Run hold test").first.wait_for(timeout=60_000)
        # The first frames compile shaders and build the scene (seconds each): wait until frames are quick.
        wait_for(lambda: self.frame_ms() < 250.0, timeout=60.0, what="the page to render smoothly")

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
    panels = ("Hand & object", "Wrist", "Model", "Eigengrasps", "Compare", "Hold test", "KAL weights")
    buttons = ("Next proposal", "Reset wrist", "Predict now", "Run hold test", "Load hand from path")
    widgets = ("Hand", "Object", "Upload object mesh", "Mode", "Show compare hand", "Layout")
    for label in (*panels, *buttons, *widgets, *(f"a{k}" for k in range(1, 10))):
        assert label in text, label
    assert "finger_A_joint_1" in text  # the joint-angle read-out
    assert tab.count("input[type=file]") == 1  # the upload button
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
    wait_for(lambda: "dro/" in tab.text(), what="the protocol and its version in the panel")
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


@needs_browser
def test_bad_upload_shows_error_and_server_keeps_serving(tab: Page, viewer: GraspViewer) -> None:
    obj_before = viewer.obj.object_id
    tab.page.locator("input[type=file]").set_input_files(
        files=[
            {"name": "broken.stl", "mimeType": "model/stl", "buffer": b"solid nonsense\nthis is not a mesh"}
        ]
    )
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


def test_update_latency_benchmark(capsys: pytest.CaptureFixture[str]) -> None:
    """``machagrasp-viewer --bench``; runs after the browser tests' server has stopped (one server at a time)."""
    assert viewer_main(["--bench", "--n", "8", "--object", "box", "--warmup", "2", "--json"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1, out  # the figures only: the server's banner goes to stderr
    result = json.loads(out[0])
    assert result["bench"] == "viewer" and result["n"] == 8
    assert result["predictions"] == 16  # both hands, every move
    assert 0.0 < result["p50_ms"] <= result["p95_ms"] <= result["max_ms"]
    assert 0.0 < result["peak_rss_mb"] < 1500.0
    lines = figure_lines(result)
    assert f"p50 {result['p50_ms']} ms" in lines[1] and f"max {result['max_ms']} ms" in lines[1]
    assert f"server peak RSS {result['peak_rss_mb']} MB" in lines[2]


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
