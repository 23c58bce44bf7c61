#!/usr/bin/env python3
"""Lays out the docs site's sources (scripts/docs.sh builds them with mkdocs).

The site mirrors the repository, so that a link that works on the repository's pages works on
the site: README.md is the front page, docs/ the pages, and the files the pages link to
(results/, studies/, ...) are copied beside them. Three kinds of page are generated from the
built tool, so that they cannot fall behind it:
  docs/reference/parameters.md     `throwcam params`
  docs/reference/python-api.md     the docstrings of the Python module
  docs/reference/commands/<c>.md   each command's page gets its `throwcam <c> --help`
  docs/reference/catalogue.md      the shipped hardware catalogue's entries, from its file
Every command that `throwcam --help` lists must have its page: a missing one fails the build.
"""
import argparse
import importlib
import inspect
import os
import re
import shutil
import subprocess
import sys

# What the pages link to, besides docs/ itself.
COPIED = ["README.md", "CHANGELOG.md", "CITATION.cff", "results", "studies", "scripts/examples",
          "tests/install/consumer", "data/real/jugglebot/README.md", "data/real/jugglebot/LICENSE",
          "data/hardware/catalogue.yaml"]


def fail(message):
    print(f"docs_pages.py: {message}", file=sys.stderr)
    sys.exit(1)


def run(argv):
    r = subprocess.run(argv, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"'{' '.join(argv)}' exited {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def commands(throwcam):
    """The subcommands that `throwcam --help` lists, in its order."""
    text = run([throwcam, "--help"])
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
        elif inside and re.match(r"^  [a-z][a-z0-9-]* ", line):
            names.append(line.split()[0])
    if not names:
        fail(f"'{throwcam} --help' lists no commands")
    return names


def parameters_page(throwcam):
    return ("# Study-file parameters\n\n"
            "Every parameter a study file takes: its type, its default, what it accepts and what "
            "it means. This page is `throwcam params`, generated when the site is built, from the "
            "same declaration that loads studies and writes `study.resolved.yaml`; see "
            "[Study files](study-files.md) for how a study is laid out.\n\n"
            + run([throwcam, "params"]))


def signature_and_text(doc):
    """pybind11's docstrings start with the signature; split it off."""
    lines = (doc or "").strip().splitlines()
    if lines and re.match(r"^\w+\(.*\)( -> .*)?$", lines[0]):
        return lines[0], "\n".join(lines[1:]).strip()
    return None, "\n".join(lines).strip()


def python_page(module_dir):
    sys.path.insert(0, module_dir)
    try:
        throwcam = importlib.import_module("throwcam")
    except ImportError as e:
        fail(f"cannot import the Python module from {module_dir}: {e}")
    out = ["# Python API", "",
           f"Generated from the docstrings of `throwcam` {throwcam.__version__} when the site was "
           "built. [From Python](python.md) shows it at work.", ""]
    names = sorted(n for n in dir(throwcam) if not n.startswith("_"))
    kinds = [("Functions", lambda o: inspect.isroutine(o)),
             ("Classes", lambda o: inspect.isclass(o) and not issubclass(o, BaseException)),
             ("Exceptions", lambda o: inspect.isclass(o) and issubclass(o, BaseException))]
    for title, belongs in kinds:
        members = [n for n in names if belongs(getattr(throwcam, n))]
        if not members:
            continue
        out += [f"## {title}", ""]
        for n in members:
            obj = getattr(throwcam, n)
            sig, text = signature_and_text(inspect.getdoc(obj))
            out += [f"### `{n}`", ""]
            if sig:
                out += ["```python", sig, "```", ""]
            if inspect.isclass(obj) and issubclass(obj, BaseException):
                bases = ", ".join(f"`{b.__module__}.{b.__qualname__}`".replace("builtins.", "")
                                  for b in obj.__bases__)
                out += [f"Derives from {bases}.", ""]
            if text:
                out += [text, ""]
            if inspect.isclass(obj) and not issubclass(obj, BaseException):
                for m in sorted(vars(obj)):
                    if m.startswith("_"):
                        continue
                    member = getattr(obj, m)
                    msig, mtext = signature_and_text(inspect.getdoc(member))
                    kind = "property" if isinstance(vars(obj)[m], property) else "method"
                    out += [f"- `{n}.{m}` ({kind})" + (f": {mtext}" if mtext else "")]
                out += [""]
    return "\n".join(out)


def catalogue_page(path):
    """The shipped catalogue's bodies, lenses and interfaces as tables, with their sources."""
    import yaml
    with open(path) as f:
        c = yaml.safe_load(f)
    cur = c.get("currency", "EUR")
    lines = [
        "# The hardware catalogue",
        "",
        "[`data/hardware/catalogue.yaml`](../../data/hardware/catalogue.yaml) is what "
        "[`throwcam network`](commands/network.md) buys from unless a study names its own "
        "(`network.catalogue`). Every figure names the datasheet it is from. Prices are "
        f"approximate single-unit list prices in {cur} as of {c['price_date']}: override them "
        "with your quotes (`network.prices`), and check each figure against the current "
        "datasheet before you buy. A camera costs its body, its lens and "
        f"{c.get('per_camera_cost', 0):g} {cur} of bracket and cabling; each interface's hosts "
        "are priced on their own.",
        "",
        "A body's sensor noise, where the catalogue gives its EMVA 1288 saturation capacity and "
        "dark noise, is the noise at half the full well in 8-bit grey levels, "
        "255 √(saturation/2 + dark²)/saturation; otherwise the study's `sensor.noise_sigma_dn`. "
        "A lens's distortion class scales the rig's k1 tolerance (low ½, medium 1, high 2): how "
        "much of its distortion a calibration leaves. A body without a trigger input runs on its "
        "own clock where the rig is triggered; a rolling shutter's readout enters the budget.",
        "",
        "## Bodies",
        "",
        "| key | model | sensor | resolution | pitch (µm) | max fps | shutter | trigger | interface | mount | price | source |",
        "|---|---|---|---|---:|---:|---|---|---|---|---:|---|",
    ]
    for b in c["bodies"]:
        shutter = b["shutter"] + (f" ({1e3 * b['readout_s']:g} ms)" if b.get("readout_s") else "")
        lines.append(
            f"| `{b['name']}` | {b['model']} | {b.get('sensor_chip', '')} | "
            f"{b['resolution_px'][0]}×{b['resolution_px'][1]} | {1e6 * b['pixel_pitch_m']:g} | "
            f"{b['max_fps']:g} | {shutter} | {'yes' if b['trigger_input'] else 'no'} | "
            f"{b['interface']} | {b['mount'].upper()} | {b['price']:g} | {b['source']} |")
    lines += ["", "## Lenses", "",
              "| key | model | focal (mm) | mount | image circle (mm) | distortion | price | source |",
              "|---|---|---:|---|---:|---|---:|---|"]
    for l in c["lenses"]:
        lines.append(
            f"| `{l['name']}` | {l['model']} | {1e3 * l['focal_length_m']:g} | {l['mount'].upper()} | "
            f"{1e3 * l['image_circle_m']:g} | {l['distortion']} | {l['price']:g} | {l['source']} |")
    lines += ["", "## Interfaces", "",
              "| key | host | bandwidth (Gbit/s) | cameras per host | price | source |",
              "|---|---|---:|---:|---:|---|"]
    for i in c["interfaces"]:
        lines.append(
            f"| `{i['name']}` | {i['host']} | {i['bandwidth_gbit_s']:g} | {i['max_cameras']} | "
            f"{i['price']:g} | {i.get('source', '')} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--throwcam", required=True, help="the built throwcam executable")
    ap.add_argument("--python", required=True, help="the folder holding the built Python module")
    ap.add_argument("--out", required=True, help="the site's source folder (made afresh)")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = args.out
    if os.path.exists(out):
        shutil.rmtree(out)
    shutil.copytree(os.path.join(root, "docs"), os.path.join(out, "docs"))
    for path in COPIED:
        source, target = os.path.join(root, path), os.path.join(out, path)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        (shutil.copytree if os.path.isdir(source) else shutil.copy)(source, target)

    reference = os.path.join(out, "docs", "reference")
    with open(os.path.join(reference, "parameters.md"), "w") as f:
        f.write(parameters_page(args.throwcam))
    with open(os.path.join(reference, "catalogue.md"), "w") as f:
        f.write(catalogue_page(os.path.join(root, "data", "hardware", "catalogue.yaml")))
    with open(os.path.join(reference, "python-api.md"), "w") as f:
        f.write(python_page(os.path.abspath(args.python)))
    missing = []
    for name in commands(args.throwcam):
        page = os.path.join(reference, "commands", f"{name}.md")
        if not os.path.exists(page):
            missing.append(f"docs/reference/commands/{name}.md")
            continue
        with open(page, "a") as f:
            f.write(f"\n## Options\n\n`throwcam {name} --help`:\n\n```\n"
                    + run([args.throwcam, name, "--help"]) + "```\n")
    if missing:
        fail("a command without its page: " + ", ".join(missing))


if __name__ == "__main__":
    main()
