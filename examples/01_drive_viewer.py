"""01 · Drive the grasp explorer from a script

Start ``machagrasp-viewer`` in-process, put the wrist beside the object, predict the articulation with the
KAL and MSE models, hold-test both hands in MuJoCo, fill a small grasp gallery, export its best grasp (JSON,
MuJoCo MJCF with a keyframe at the grasp, and a Python snippet), and save a screenshot of the browser view.

    python examples/01_drive_viewer.py --hand robotiq3f --object mug --out test-artifacts/01_drive_viewer.png

The screenshot needs a browser: Debian's chromium, driven headless by Playwright (skipped when absent).
Where the hand's default checkpoints are not shipped, ``--untrained-if-missing`` (default) uses randomly
initialised models.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import tyro

from app import GraspViewer, ViewerConfig, format_outcome
from app.bench import free_port
from machagrasp.hand import load_hand
from machagrasp.predict import MachaGrasp, default_checkpoints
from machagrasp.sim import wrist_from_surface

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


def main(
    hand: str = "robotiq3f",
    object: str = "mug",
    port: int = 0,
    out: Path = Path("test-artifacts/01_drive_viewer.png"),
    untrained_if_missing: bool = True,
) -> None:
    """Run the script.

    Args:
        hand: URDF path or bundled hand name.
        object: mesh path, demo object name or ``procedural:<family>:<seed>``.
        port: port to serve on (0: a free one).
        out: where the screenshot goes.
        untrained_if_missing: use untrained models when the hand's default checkpoints are not shipped.
    """
    # 1. Start the viewer. With no models given it loads the hand's default pair of checkpoints.
    kal, mse, label = default_checkpoints(load_hand(hand))
    predictor = compare = None
    if untrained_if_missing and not (kal.is_file() and mse.is_file()):
        print(f"default checkpoints ({label}) not found: using untrained models")
        predictor = MachaGrasp.untrained(name="KAL", seed=0)
        compare = MachaGrasp.untrained(name="MSE", seed=1)
    viewer = GraspViewer(
        ViewerConfig(hand=hand, object=object, port=port or free_port()), predictor=predictor, compare=compare
    )
    print(f"viewer at {viewer.url}")
    try:
        # 2. Set a wrist pose: approach the object's +x side, palm 0.2·D off its surface.
        side = np.array([float(viewer.obj.mesh.bounds[1][0]), 0.0, 0.0])
        T_object_wrist = wrist_from_surface(viewer.hand, side, np.array([1.0, 0.0, 0.0]), k=0.2, roll=0.0)
        viewer.set_wrist(T_object_wrist, wait=True)

        # 3. Predict (live mode already did on the wrist move; this runs both models again explicitly).
        amplitudes = viewer.predict()
        for slot, a in amplitudes.items():
            print(f"{viewer.slots[slot].label:>4} amplitudes: {np.round(a, 2)}")
            print(f"     q (deg): {np.round(np.degrees(viewer.q(slot)), 1)}")

        # 4. Hold-test every visible hand (the same background job the button starts), and wait for it.
        for outcome in viewer.run_hold_test(wait=True):
            print(format_outcome(outcome).replace("**", ""))

        # 5. A gallery: 4 wrist proposals, predicted and hold-tested in the background, best first. Show the
        #    best one and export it next to the screenshot (the files the Export panel downloads).
        gallery = viewer.fill_gallery(4, wait=True)
        for i, g in enumerate(gallery):
            verdict = "holds" if g.success else g.result.reason if g.result else "untested"
            print(f"gallery #{i + 1}: {verdict}, margin {g.margin:.2f}")
        viewer.show_grasp(gallery[0])
        out.parent.mkdir(parents=True, exist_ok=True)
        for name, data in (viewer.export_json(), viewer.export_mjcf()):
            (out.parent / name).write_bytes(data)
            print(f"exported {out.parent / name}")
        (out.parent / "01_grasp.py").write_text(viewer.export_snippet())

        # 6. Screenshot: open the page in headless Chromium, let the scene arrive, save it.
        if not CHROMIUM.exists():
            print(f"{CHROMIUM} not found: no screenshot")
            return
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            page.goto(viewer.url, wait_until="domcontentloaded")
            page.get_by_text("Run hold test").first.wait_for(timeout=60_000)
            time.sleep(2.0)
            out.parent.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(out))
            print(f"screenshot: {out}")
            # viser's own renderer: the 3D view only, rendered by the connected tab (slow in software WebGL).
            try:
                render = viewer.screenshot(out.with_name(out.stem + "_render.jpg"), height=600, width=800)
                print(f"3D view: {render}")
            except TimeoutError as e:
                print(f"no 3D render: {e}")
            browser.close()
    finally:
        viewer.stop()


if __name__ == "__main__":
    tyro.cli(main)
