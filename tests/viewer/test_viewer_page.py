"""The viewer page in a real browser: headless Chromium (Debian's), no network, opens the page
that `placegrasp demo` writes from disk and must report every gripper drawn and show a picture."""
import json
import os
import re
import shutil
import subprocess

import pytest
from PIL import Image

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu",
    # WebGL in software (SwiftShader) when there is no GPU.
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    # No network: every request would go to a proxy on a closed port.
    "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>",
    "--window-size=1280,800", "--virtual-time-budget=15000",
]


def chromium():
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if not path:
        pytest.skip("chromium is not installed (make deps installs Debian's chromium)")
    return path


def browse(page, *args, profile):
    completed = subprocess.run(
        [chromium(), *CHROMIUM_FLAGS, f"--user-data-dir={profile}", *args, f"file://{page}"],
        capture_output=True, text=True, timeout=180)
    assert completed.returncode == 0, completed.stderr[-2000:]
    return completed.stdout


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    cli = os.environ.get("PLACEGRASP_CLI")
    if not cli:
        pytest.skip("PLACEGRASP_CLI is not set (run these tests through ctest / make test)")
    out = tmp_path_factory.mktemp("demo")
    completed = subprocess.run([cli, "demo", "--out", str(out), "--quiet"], capture_output=True,
                               text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr
    return out


def test_the_page_needs_no_network(demo):
    html = (demo / "view.html").read_text()
    # Scripts come inline or as data: URLs, never from a server.
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)
    assert re.search(r'"three"\s*:\s*"data:text/javascript;base64,', html)


def test_the_browser_draws_every_gripper(demo, tmp_path):
    dom = browse(demo / "view.html", "--dump-dom", profile=tmp_path / "profile")
    status = re.search(r'<div id="status"([^>]*)>([^<]*)<', dom)
    assert status, dom[-2000:]
    attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', status.group(1)))
    assert "error" not in attributes, attributes
    result = json.loads((demo / "result.json").read_text())
    expected = len(result["grasps"])
    assert attributes["grippers-total"] == str(expected)
    assert attributes["grippers-drawn"] == str(expected), status.group(2)
    # Infeasible grasps are counted by reason, and the selected grasp's motions have a layer.
    for reason, count in result["counts"].items():
        if reason in ("grasps", "feasible", "placements") or count == 0:
            continue
        selected = result["selected"] is not None and result["selected"]["reason"] == reason
        label = reason.replace("_", " ") + ("" if reason != "pick_collision" else " (at g0)")
        assert f"{label} ({count - selected})" in dom, (reason, count)
    assert ("motions: approach, lift, place leg, retreat" in dom) == isinstance(result["motion"], dict)


def test_the_screenshot_shows_the_scene(demo, tmp_path):
    shot = tmp_path / "viewer.png"
    browse(demo / "view.html", f"--screenshot={shot}", profile=tmp_path / "profile")
    image = Image.open(shot).convert("RGB")
    assert image.size == (1280, 800)
    pixels = list(image.getdata())
    background = max(set(pixels), key=pixels.count)
    share = sum(p != background for p in pixels) / len(pixels)
    assert share > 0.2, f"only {share:.1%} of the screenshot differs from its background"
    # Feasible (green) and infeasible (red) grippers are both on screen.
    green = sum(g > 120 and g > r + 60 and g > b + 60 for r, g, b in pixels)
    red = sum(r > 120 and r > g + 60 and r > b + 60 for r, g, b in pixels)
    assert green > 1000 and red > 1000, (green, red)
    keep = os.environ.get("PLACEGRASP_SCREENSHOT")
    if keep:
        shutil.copyfile(shot, keep)
