#!/usr/bin/env python3
"""Checks the modelDescription.xml of the FMUs `smarm fmu` makes against FMI 2.0 (§2.2):
well formed; the root's and CoSimulation's attributes; value references and names unique;
every causality/variability pair and every initial one of those the standard's tables allow
(written here from the standard's text, §2.2.7); a start exactly where the standard wants one;
every unit defined; the model structure listing exactly the outputs. And the archive itself:
its CRCs, the binary where modelIdentifier says. Usage: check_model_description.py SMARM."""

import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

# FMI 2.0 §2.2.7, the table of causality (columns) and variability (rows): the legal pairs,
# each with the initial values allowed and the default (None: initial must not be given).
CAUSALITIES = ["parameter", "calculatedParameter", "input", "output", "local", "independent"]
VARIABILITIES = ["constant", "fixed", "tunable", "discrete", "continuous"]
LEGAL = {
    ("constant", "output"): (["exact"], "exact"),
    ("constant", "local"): (["exact"], "exact"),
    ("fixed", "parameter"): (["exact"], "exact"),
    ("tunable", "parameter"): (["exact"], "exact"),
    ("fixed", "calculatedParameter"): (["calculated", "approx"], "calculated"),
    ("tunable", "calculatedParameter"): (["calculated", "approx"], "calculated"),
    ("discrete", "input"): ([], None),
    ("continuous", "input"): ([], None),
    ("discrete", "output"): (["calculated", "exact", "approx"], "calculated"),
    ("continuous", "output"): (["calculated", "exact", "approx"], "calculated"),
    ("fixed", "local"): (["calculated", "approx"], "calculated"),
    ("tunable", "local"): (["calculated", "approx"], "calculated"),
    ("discrete", "local"): (["calculated", "exact", "approx"], "calculated"),
    ("continuous", "local"): (["calculated", "exact", "approx"], "calculated"),
    ("continuous", "independent"): ([], None),
}
TYPES = ["Real", "Integer", "Boolean", "String", "Enumeration"]
CAPABILITIES = {
    "canHandleVariableCommunicationStepSize": "true",
    "canGetAndSetFMUstate": "true",
    "canSerializeFMUstate": "true",
    "needsExecutionTool": "false",
}


def problems_of(xml_text, archive_names):
    """Every way the document breaks the standard, as lines."""
    out = []
    try:
        root = ET.fromstring(xml_text)
    except ET.ParseError as e:
        return [f"not well formed: {e}"]
    if root.tag != "fmiModelDescription":
        out.append(f"root is <{root.tag}>")
    if root.get("fmiVersion") != "2.0":
        out.append(f"fmiVersion {root.get('fmiVersion')!r}")
    for a in ("modelName", "guid"):
        if not root.get(a):
            out.append(f"no {a}")
    cs = root.find("CoSimulation")
    if cs is None:
        out.append("no <CoSimulation>")
    else:
        ident = cs.get("modelIdentifier", "")
        if not ident.isidentifier():
            out.append(f"modelIdentifier {ident!r} is not a C identifier")
        if f"binaries/linux64/{ident}.so" not in archive_names:
            out.append(f"no binaries/linux64/{ident}.so in the archive")
        for a, v in CAPABILITIES.items():
            if cs.get(a) != v:
                out.append(f"CoSimulation {a}={cs.get(a)!r}, expected {v}")
    units = {u.get("name") for u in root.iterfind("UnitDefinitions/Unit")}
    for u in root.iterfind("UnitDefinitions/Unit"):
        if len(u.findall("BaseUnit")) > 1:
            out.append(f"unit {u.get('name')} has more than one BaseUnit")
    de = root.find("DefaultExperiment")
    if de is None:
        out.append("no <DefaultExperiment>")
    else:
        start, stop, tol = (float(de.get(a, "nan")) for a in ("startTime", "stopTime", "tolerance"))
        if not (start < stop and 0 < tol < 1):
            out.append(f"DefaultExperiment start {start} stop {stop} tolerance {tol}")
    variables = root.findall("ModelVariables/ScalarVariable")
    if not variables:
        out.append("no variables")
    names, refs, outputs, unknowns = set(), set(), [], []
    for index, v in enumerate(variables, start=1):
        name = v.get("name")
        where = f"variable {index} ({name})"
        if not name or name in names:
            out.append(f"{where}: name missing or repeated")
        names.add(name)
        try:
            vr = int(v.get("valueReference"))
        except (TypeError, ValueError):
            out.append(f"{where}: no valueReference")
            continue
        if vr in refs:
            out.append(f"{where}: valueReference {vr} repeated")
        refs.add(vr)
        causality = v.get("causality", "local")
        variability = v.get("variability", "continuous")
        if causality not in CAUSALITIES or variability not in VARIABILITIES:
            out.append(f"{where}: causality {causality!r} variability {variability!r}")
            continue
        legal = LEGAL.get((variability, causality))
        if legal is None:
            out.append(f"{where}: causality {causality} with variability {variability} is illegal")
            continue
        allowed, default = legal
        initial = v.get("initial")
        if initial is not None and initial not in allowed:
            out.append(f"{where}: initial {initial!r} is illegal for {causality}/{variability}")
        initial = initial or default
        types = [c for c in v if c.tag in TYPES]
        if len(types) != 1:
            out.append(f"{where}: {len(types)} type elements")
            continue
        t = types[0]
        if variability == "continuous" and t.tag != "Real":
            out.append(f"{where}: a continuous {t.tag} (only a Real can be continuous)")
        wants_start = causality == "input" or initial in ("exact", "approx")
        if wants_start and t.get("start") is None:
            out.append(f"{where}: no start, which {causality}/{initial} needs")
        if not wants_start and t.get("start") is not None:
            out.append(f"{where}: a start, which initial={initial} forbids")
        if t.get("unit") is not None and t.get("unit") not in units:
            out.append(f"{where}: unit {t.get('unit')!r} is not in UnitDefinitions")
        if t.tag in ("Real", "Integer") and t.get("start") is not None:
            x = float(t.get("start"))
            lo, hi = (float(t.get(a)) if t.get(a) is not None else None for a in ("min", "max"))
            if (lo is not None and x < lo) or (hi is not None and x > hi):
                out.append(f"{where}: start {x} outside [{lo}, {hi}]")
        if causality == "output":
            outputs.append(index)
            if initial in ("calculated", "approx"):
                unknowns.append(index)
    listed = [int(u.get("index")) for u in root.iterfind("ModelStructure/Outputs/Unknown")]
    if listed != outputs:
        out.append(f"ModelStructure/Outputs lists {listed}, the outputs are {outputs}")
    initial_listed = [int(u.get("index")) for u in root.iterfind("ModelStructure/InitialUnknowns/Unknown")]
    if initial_listed != sorted(initial_listed) or not set(unknowns) <= set(initial_listed):
        out.append(f"ModelStructure/InitialUnknowns {initial_listed} misses outputs {unknowns}")
    return out


def self_test():
    """The checker refuses what the standard refuses: each doctored document has a problem."""
    good = ('<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{{g}}">'
            '<CoSimulation modelIdentifier="m" needsExecutionTool="false"'
            ' canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true"'
            ' canSerializeFMUstate="true"/>'
            '<DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6"/>'
            '<ModelVariables>{v}</ModelVariables><ModelStructure><Outputs>{o}</Outputs>'
            '<InitialUnknowns>{o}</InitialUnknowns></ModelStructure></fmiModelDescription>')
    names = ["binaries/linux64/m.so"]
    out = '<ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>'
    ok = good.format(v=out, o='<Unknown index="1"/>')
    assert problems_of(ok, names) == [], problems_of(ok, names)
    bad = [
        '<ScalarVariable name="u" valueReference="1" causality="input" variability="tunable"><Real start="0"/></ScalarVariable>',
        '<ScalarVariable name="p" valueReference="1" causality="parameter" variability="continuous"><Real start="0"/></ScalarVariable>',
        '<ScalarVariable name="p" valueReference="1" causality="parameter" variability="tunable"><Real/></ScalarVariable>',
        '<ScalarVariable name="u" valueReference="1" causality="input" initial="exact"><Real start="0"/></ScalarVariable>',
        '<ScalarVariable name="y" valueReference="1" causality="output" initial="calculated"><Real start="1"/></ScalarVariable>',
        '<ScalarVariable name="y" valueReference="1" causality="output"><Integer/></ScalarVariable>',
        '<ScalarVariable name="y" valueReference="1" causality="output"><Real unit="furlong"/></ScalarVariable>',
        out + out.replace('name="y"', 'name="z"'),
    ]
    for v in bad:
        assert problems_of(good.format(v=v, o=""), names), v
    assert problems_of(ok.replace('fmiVersion="2.0"', 'fmiVersion="3.0"'), names)
    assert problems_of(ok, []), "a missing binary"
    assert problems_of(ok[:-5], names), "not well formed"


def main():
    smarm = sys.argv[1]
    self_test()
    cases = [
        ["--preset", "step"],
        ["--preset", "step", "--plant-only"],
        ["--preset", "paper-tracking", "--set", "controller.type=pid"],
        ["--preset", "paper-tracking", "--set", "controller.type=sliding_mode"],
        ["--preset", "paper-hysteresis"],
    ]
    failures = 0
    with tempfile.TemporaryDirectory() as d:
        for i, args in enumerate(cases):
            fmu = Path(d) / f"case{i}.fmu"
            subprocess.run([smarm, "fmu", str(fmu), *args], check=True, capture_output=True)
            with zipfile.ZipFile(fmu) as z:
                bad = z.testzip()
                if bad:
                    print(f"{args}: {bad}: bad CRC")
                    failures += 1
                problems = problems_of(z.read("modelDescription.xml"), z.namelist())
                for name in ("resources/scenario.json", "resources/smarm-fmu.json"):
                    if name not in z.namelist():
                        problems.append(f"no {name}")
            for p in problems:
                print(f"{' '.join(args)}: {p}")
            failures += len(problems)
    print(f"{len(cases)} FMUs checked, {failures} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
