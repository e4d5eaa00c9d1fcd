"""`make python`'s install, checked without touching the user's site-packages: the python
component is installed under a temporary DESTDIR, and a fresh interpreter whose user base points
there, with no PYTHONPATH, must import placegrasp from it.

Usage: install_check.py BUILD_DIR PLACEGRASP_PYTHON_SITE
"""
import os
import site
import subprocess
import sys
import tempfile

build_dir, install_site = sys.argv[1], sys.argv[2]
if os.path.abspath(install_site) != os.path.abspath(site.getusersitepackages()):
    print(f"skipped: PLACEGRASP_PYTHON_SITE is {install_site}, not this Python's user site")
    sys.exit(0)
with tempfile.TemporaryDirectory() as root:
    env = dict(os.environ, DESTDIR=root)
    subprocess.run(["cmake", "--install", build_dir, "--component", "python"], env=env,
                   check=True, stdout=subprocess.DEVNULL)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONUSERBASE"] = root + site.getuserbase()
    found = subprocess.run([sys.executable, "-c", "import placegrasp; print(placegrasp.__file__)"],
                           env=env, cwd=root, check=True, capture_output=True, text=True)
    path = found.stdout.strip()
    if not path.startswith(root):
        sys.exit(f"placegrasp was imported from {path}, not from the installed copy under {root}")
    print(f"placegrasp imports from the installed copy: {path}")
