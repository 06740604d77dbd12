"""Fuzz: 600 mutated case files through `lisse check`; every one ends in a verdict or one clear
error line (exit 0 or 2), never a traceback."""
import copy
import math
import random


import lisse
from lisse import cli
from lisse.case import case_to_toml
from lisse.case.toml_file import tomllib

VALUES = [-1, 0, 1e-9, 1e9, math.nan, math.inf, -math.inf, "x", "", True, False, [], [1], [1.0, 2.0, 3.0],
          {}, {"a": 1}, 2, 0.5, 3, "wendland_c2", "cubic", "summation", [0.0, 0.0], [[1, 2]], -0.0]


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v == math.inf else ("-inf" if v == -math.inf else repr(v)))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{ " + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + " }"


def dump(d):
    lines = [f"{k} = {toml_value(v)}" for k, v in d.items() if not (isinstance(v, list) and v and
                                                                      all(isinstance(t, dict) for t in v))]
    for k, v in d.items():
        if isinstance(v, list) and v and all(isinstance(t, dict) for t in v):
            for t in v:
                lines += ["", f"[[{k}]]"] + [f"{a} = {toml_value(b)}" for a, b in t.items()]
    return "\n".join(lines) + "\n"


def paths(d, prefix=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield prefix + (k,)
            yield from paths(v, prefix + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield prefix + (i,)
            yield from paths(v, prefix + (i,))


def mutate(d, rng):
    d = copy.deepcopy(d)
    for _ in range(rng.choice([1, 1, 2, 3])):
        ps = list(paths(d))
        path = rng.choice(ps)
        parent = d
        for k in path[:-1]:
            parent = parent[k]
        op = rng.random()
        if op < 0.2 and isinstance(parent, dict):
            del parent[path[-1]]
        elif op < 0.3 and isinstance(parent, dict):
            parent["unknown_" + str(rng.randint(0, 9))] = rng.choice(VALUES)
        else:
            parent[path[-1]] = copy.deepcopy(rng.choice(VALUES))
    return d


def seeds():
    out = []
    for name in lisse.BUILTIN:
        d = tomllib.loads(case_to_toml(lisse.builtin_case(name)))
        d["dp"] = 0.05
        out.append(d)
    return out


def test_fuzzed_case_files_never_raise(tmp_path, capsys):
    rng = random.Random(20261214)
    base = seeds()
    verdicts = {0: 0, 2: 0}
    n = 600
    for k in range(n):
        d = mutate(rng.choice(base), rng)
        f = tmp_path / f"case_{k}.toml"
        text = dump(d)
        if k % 5 == 0:  # also break the TOML text itself
            i = rng.randrange(len(text))
            text = text[:i] + rng.choice(["", "=", "[", "\"", "]]", "\n", "x"]) + text[i + rng.randint(0, 3):]
        f.write_text(text)
        try:
            code = cli.main(["check", str(f), "--no-timing"])
        except SystemExit as e:  # argparse
            code = e.code
        out = capsys.readouterr()
        assert code in verdicts, (text, out.err)
        assert "Traceback" not in out.err
        if code == 2:
            line = out.err.strip().splitlines()[-1] if out.err.strip() else out.out.strip().splitlines()[-1]
            assert line.startswith("lisse: error:") or line.startswith("REFUSED"), (text, out)
        verdicts[code] += 1
    print("verdicts", verdicts)
    assert sum(verdicts.values()) == n
    assert verdicts[2] > 100 and verdicts[0] > 10, verdicts
