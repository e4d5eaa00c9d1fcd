"""The trial replay page in a real browser: headless Chromium (Debian's), no network, opens the
page that `placegrasp trial --html` writes for the demo's selected grasp, must load every keyframe
and show the scene (the README's replay picture is this test's screenshot)."""
import json
import os
import re
import shutil
import subprocess

import pytest
from PIL import Image

from test_viewer_page import browse, demo  # noqa: F401 (demo is a fixture used below)


@pytest.fixture(scope="module")
def replay(demo):
    completed = subprocess.run(
        [os.environ["PLACEGRASP_CLI"], "trial", str(demo / "scene.yaml"), "--result",
         str(demo / "result.json"), "--out", str(demo / "trial.json"), "--html",
         str(demo / "trial.html"), "--quiet"], capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr
    return demo


def test_the_replay_page_needs_no_network_and_holds_the_trial(replay):
    html = (replay / "trial.html").read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)
    (trial,) = json.loads((replay / "trial.json").read_text())["trials"]
    assert "keyframes" not in trial  # they live in the page only
    assert f'"grasp":{trial["grasp"]}' in html


def test_the_browser_loads_every_keyframe(replay, tmp_path):
    dom = browse(replay / "trial.html", "--dump-dom", profile=tmp_path / "profile")
    status = re.search(r'<div id="status"([^>]*)>([^<]*)<', dom)
    assert status, dom[-2000:]
    attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', status.group(1)))
    assert "error" not in attributes, attributes
    assert attributes["trials"] == "1"
    assert int(attributes["keyframes"]) > 100  # 20 ms apart over several seconds
    assert 'id="timeline"' in dom and 'id="play"' in dom and 'id="time"' in dom


def test_the_replay_screenshot_shows_the_scene(replay, tmp_path):
    shot = tmp_path / "replay.png"
    browse(replay / "trial.html", f"--screenshot={shot}", profile=tmp_path / "profile")
    image = Image.open(shot).convert("RGB")
    pixels = list(image.getdata())
    background = max(set(pixels), key=pixels.count)
    share = sum(p != background for p in pixels) / len(pixels)
    assert share > 0.1, f"only {share:.1%} of the screenshot differs from its background"
    keep = os.environ.get("PLACEGRASP_REPLAY_SCREENSHOT")
    if keep:
        shutil.copyfile(shot, keep)
