#!/usr/bin/env python3
"""Renders docs/PARAMETERS.md, the reference of every registered parameter (the keys of a
scenario file, `--set NAME=V`, `--vary`, the workbench's Parameters dock and Python's params),
from the registry itself through the Python module, so the table says what the program does:

    PYTHONPATH=build/python python3 scripts/render_parameters.py           # writes it
    PYTHONPATH=build/python python3 scripts/render_parameters.py --check   # exit 1 if stale

ctest runs the check (parameters_rendered)."""
import json
import os
import sys
from collections import Counter

import hexafly

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "docs", "PARAMETERS.md")
GROUPS = [("", "The run"), ("arena.", "The arena"), ("controller.", "The controller (CNN-CPG and legs)"),
          ("physics.", "The physics (ODE)"), ("reference.", "The reference speed"),
          ("learning.", "The Motor Map, the protocol and the reflex")]


def shown(value):
    """A default as a user writes it (the robot relative to the resources folder)."""
    if isinstance(value, str) and os.path.isabs(value) and "/resources/" in value:
        return "resources/" + value.split("/resources/", 1)[1]
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    if isinstance(value, list) and value and all(isinstance(v, (int, float)) for v in value):
        return ",".join(shown(v) for v in value)
    if isinstance(value, (dict, list)):
        return json.dumps(value)
    return json.dumps(value).strip('"')


def default_text(name, experiments, defaults, null_means=None):
    """The most common default, then the experiments whose default differs: "450 (learn 1500)"."""
    values = [(k, shown(defaults[k][name])) for k in experiments if name in defaults[k]]
    if not values:
        return "—"
    common = Counter(v for _, v in values).most_common(1)[0][0]
    others = [f"{k} {v}" for k, v in values if v != common]
    if common == "null" and null_means and not others:
        return f"`null`: {null_means}"
    return f"`{common}`" + (f" ({'; '.join(others)})" if others else "") + \
        (f"; null: {null_means}" if null_means else "")


def values_text(p):
    """What the registry accepts: its choices, or its range with the unit (ParamInfo::rangeText)."""
    if p["choices"]:
        return ", ".join(f"`{c}`" for c in p["choices"])
    if p["type"] == "bool":
        return "`true`, `false`"
    if p["type"] in ("text", "json"):
        return {"text": "text", "json": "JSON"}[p["type"]] + (f", {p['unit']}" if p["unit"] else "")
    return ("integer in " if p["type"] == "integer" else "") + p["range"]


def cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def render():
    params = hexafly._hexafly.parameters()
    kinds = sorted({k for p in params for k in p["experiments"]})
    defaults = {k: json.loads(hexafly._hexafly.defaults(k)) for k in kinds}
    out = ["# Parameters", "",
           "Rendered by `scripts/render_parameters.py` from the program's registry; do not edit by hand.",
           "Every parameter below is a key of a scenario file (docs/FORMATS.md), `--set NAME=V` and",
           "`--vary NAME=V1,V2` on the command line (or its short option), a row of the workbench's",
           "Parameters dock and a key of Python's `params`; `hexafly --help` prints the same. A model",
           "(`--model`, `hexafly --headless models`) is a named set of these values, laid under the ones",
           "given. A value out of range, or a parameter the experiment does not take, is refused with a",
           "message naming it (exit status 2).", ""]
    for prefix, title in GROUPS:
        rows = [p for p in params if (p["name"].startswith(prefix) if prefix else "." not in p["name"])]
        if not rows:
            continue
        out += [f"## {title}", "", "| parameter | values | default | experiments | meaning |", "|---|---|---|---|---|"]
        for p in rows:
            name = f"`{p['name']}`" + (f" (`{p['option']}`)" if p["option"] else "")
            exps = ", ".join(p["experiments"]) if len(p["experiments"]) < len(kinds) else "all"
            out.append(f"| {name} | {cell(values_text(p))} | {cell(default_text(p['name'], p['experiments'], defaults, p.get('null_means')))}"
                       f" | {exps} | {cell(p['description'])} |")
        out.append("")
    return "\n".join(out)


def main():
    text = render()
    if "--check" in sys.argv[1:]:
        old = open(OUT).read() if os.path.exists(OUT) else ""
        if old != text:
            sys.exit(f"{os.path.normpath(OUT)} is stale: run PYTHONPATH=build/python python3 scripts/render_parameters.py")
        return
    with open(OUT + ".tmp", "w") as f:
        f.write(text)
    os.replace(OUT + ".tmp", OUT)


if __name__ == "__main__":
    main()
