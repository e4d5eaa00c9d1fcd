"""Every option of `placegrasp filter` and `placegrasp compare` exists in Python.

The flags are read from the command line's own --help, so a flag added without a Python keyword
fails here. A flag --x-y maps to the keyword x_y of the function, except the few below that are
about files or the terminal, which Python answers with a method or a keyword of its own.
"""
import os
import re
import subprocess

import placegrasp
import pytest

CLI = os.environ["PLACEGRASP_CLI"]

# CLI flag -> where Python offers the same thing, for flags that are not keywords.
NOT_KEYWORDS = {
    "filter": {"--out": "FilterRun.write", "--export-ply": "FilterRun.write_ply",
               "--quiet": "progress", "--help": None},
    "compare": {"--out": "return value 'methods'", "--per-grasp": "return value 'per_grasp'",
                "--quiet": "progress", "--help": None},
}


def flags(command):
    text = subprocess.run([CLI, command, "--help"], capture_output=True, text=True,
                          check=True).stdout
    return sorted(set(re.findall(r"(?<![\w-])(--[a-z][a-z-]*)", text)))


def keywords(function):
    # pybind11 puts the signature on the docstring's first line: name(arg: type = default, ...)
    signature = function.__doc__.splitlines()[0]
    return set(re.findall(r"(\w+): ", signature))


@pytest.mark.parametrize("command", ["filter", "compare"])
def test_every_flag_has_a_python_keyword(command):
    function = getattr(placegrasp, command)
    names = keywords(function)
    missing = []
    for flag in flags(command):
        if flag in NOT_KEYWORDS[command]:
            continue
        if flag[2:].replace("-", "_") not in names:
            missing.append(flag)
    assert not missing, "%s flags without a Python keyword in placegrasp.%s: %s" % (
        command, command, ", ".join(missing))


def test_the_other_flags_have_their_python_counterpart():
    assert hasattr(placegrasp.FilterRun, "write") and hasattr(placegrasp.FilterRun, "write_ply")
    for command in ("filter", "compare"):
        assert "progress" in keywords(getattr(placegrasp, command))


def test_defaults_are_the_command_lines():
    text = subprocess.run([CLI, "filter", "--help"], capture_output=True, text=True,
                          check=True).stdout
    signature = placegrasp.filter.__doc__.splitlines()[0]
    for flag, default in re.findall(r"(--[a-z-]+) [A-Z]+=(\S+)", text):
        keyword = flag[2:].replace("-", "_")
        match = re.search(keyword + r": \w+ = ([^,)]+)", signature)
        assert match, keyword
        python = match.group(1).strip("'")
        assert float(python) == float(default) if re.match(r"^[\d.e+-]+$", default) \
            else python == default, (flag, default, python)
