"""Shared fixtures: the paper's study, a small copy of it, and a runner for the throwcam CLI
(the same work through the command line, to compare with)."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("THROWCAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXE = os.environ.get("THROWCAM_EXE", str(SOURCE / "build/release/app/throwcam"))
SCENE = SOURCE / "studies/paper/scene.yaml"


@pytest.fixture(scope="session")
def throwcam():
    import throwcam as module
    return module


@pytest.fixture(scope="session")
def scene(throwcam):
    return throwcam.load_study(str(SCENE))


def with_ideal_rig(text):
    """A study's text with its rig section replaced by `rig: ideal` (the exact rig)."""
    lines, out, skipping = text.splitlines(), [], False
    for line in lines:
        if line.startswith("rig:"):
            skipping = True
            continue
        if skipping and (line.startswith(" ") or line.startswith("#")):
            continue
        skipping = False
        out.append(line)
    return "\n".join(out) + "\nrig: ideal\n"


@pytest.fixture()
def small_scene(tmp_path):
    """The paper's scene with 6 throws and the exact (ideal) rig, as a file."""
    path = tmp_path / "small.yaml"
    path.write_text(with_ideal_rig(
        SCENE.read_text().replace("throws: 50", "throws: 6")
        .replace("plant_file: lab.yaml", f"plant_file: {SCENE.parent / 'lab.yaml'}")))
    return path


def run_cli(*args):
    """Runs throwcam; returns (exit code, stdout, stderr)."""
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr
