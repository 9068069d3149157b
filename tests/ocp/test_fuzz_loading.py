"""Hostile scenario files (issue 8): every malformed, mistyped, non-finite, out-of-range or
oversized file is rejected with one line naming the file and the key (exit code 2 from the
CLI), never a traceback and never silent acceptance."""
import json
import math
import os
import tomllib

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from ocp import ScenarioError, load_scenario
from verification.cli import main

VALID = {
    "name": "fuzz", "horizon": 6, "dt": 1.0,
    "closed_loop": {"steps": 6, "replan_every": 1},
    "vehicle": {"model": "single_integrator", "x0": [0.0, 0.0], "u_min": [-2.0, -2.0], "u_max": [2.0, 2.0]},
    "mission": {"type": "reach_point", "desired_speed": 2.0, "weights": [0.02], "target": [10.0, 0.0]},
    "obstacles": [
        {"shape": "ellipse", "center": [3.0, 1.0], "velocity": [0.0, -0.5], "radii": [1.5, 1.0],
         "motion": [{"step": 2, "velocity": [0.5, 0.0]}], "appear": 1},
        {"shape": "wall", "normal": [0.0, -1.0], "offset": -5.0, "scale": 1.0},
    ],
}


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        # JSON's escapes are valid TOML basic-string escapes; TOML also wants DEL escaped
        return json.dumps(v, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(v)


def to_toml(data: dict) -> str:
    """Enough of a TOML writer for scenario files: scalars first, then tables, then arrays of tables."""
    lines = [f"{k} = {_value(v)}" for k, v in data.items() if not isinstance(v, dict) and not _tables(v)]
    for k, v in data.items():
        if isinstance(v, dict):
            lines += [f"[{k}]"] + [f"{kk} = {_value(vv)}" for kk, vv in v.items()]
    for k, v in data.items():
        if _tables(v):
            for table in v:
                lines += [f"[[{k}]]"] + [f"{kk} = {_value(vv)}" for kk, vv in table.items()]
    return "\n".join(lines) + "\n"


def _tables(v) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(t, dict) for t in v)


def _copy(data):
    return tomllib.loads(to_toml(data))


def test_the_writer_round_trips_and_the_base_file_is_valid(tmp_path):
    assert _copy(VALID) == VALID
    path = tmp_path / "ok.toml"
    path.write_text(to_toml(VALID))
    assert load_scenario(path).obstacles[0].appear == 1


# (key path, kind): every leaf of the valid file and what kind of value it takes
LEAVES = [(("horizon",), "int+"), (("dt",), "num+"), (("name",), "str"),
          (("closed_loop", "steps"), "int+"), (("closed_loop", "replan_every"), "int+"),
          (("vehicle", "model"), "str"), (("vehicle", "x0"), "vec"), (("vehicle", "u_min"), "vec"),
          (("vehicle", "u_max"), "vec"), (("mission", "type"), "str"), (("mission", "desired_speed"), "num+"),
          (("mission", "weights"), "vec+"), (("mission", "target"), "vec"),
          (("obstacles", 0, "shape"), "str"), (("obstacles", 0, "center"), "vec"),
          (("obstacles", 0, "velocity"), "vec"), (("obstacles", 0, "radii"), "vec+"),
          (("obstacles", 0, "appear"), "int0"), (("obstacles", 0, "motion", 0, "step"), "int0"),
          (("obstacles", 0, "motion", 0, "velocity"), "vec"),
          (("obstacles", 1, "normal"), "unit"), (("obstacles", 1, "offset"), "num"), (("obstacles", 1, "scale"), "num+")]

WRONG_TYPE = {
    "num": [st.text(max_size=5), st.booleans(), st.just([1.0]), st.just({"a": 1})],
    "int": [st.floats(0.1, 0.9), st.text(max_size=5), st.booleans(), st.just([1])],
    "str": [st.integers(), st.booleans(), st.just(["a"]), st.floats(allow_nan=False)],
    "vec": [st.text(max_size=5), st.floats(allow_nan=False), st.booleans(), st.just(["a", "b"]),
            st.just([[1.0, 2.0]]), st.just({"x": 1.0})],
}
NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
BAD_RANGE = {
    "int+": st.one_of(st.integers(-10**6, 0), st.just(10**9)),
    "int0": st.integers(-10**6, -1),
    "num+": st.floats(-1e6, 0.0),
    "vec+": st.lists(st.floats(-1e6, 0.0), min_size=2, max_size=2),
    "unit": st.lists(st.floats(2.0, 10.0), min_size=2, max_size=2),
    "str": st.sampled_from(["", "no such thing", "../../etc/passwd", "x" * 101]),
}


def _base_kind(kind):
    return {"int+": "int", "int0": "int", "num+": "num", "vec+": "vec", "unit": "vec"}.get(kind, kind)


def _set(data, path, value):
    node = data
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def _key_text(path) -> str:
    text = ""
    for p in path:
        text += f"[{p}]" if isinstance(p, int) else (f".{p}" if text else p)
    return text


@st.composite
def mutations(draw):
    path, kind = draw(st.sampled_from(LEAVES))
    base = _base_kind(kind)
    category = draw(st.sampled_from(["type", "non_finite", "range", "oversized"]))
    if category == "non_finite" and base in ("num", "vec"):
        value = draw(NON_FINITE) if base == "num" else [0.0, draw(NON_FINITE)]
    elif category == "range" and kind in BAD_RANGE:
        value = draw(BAD_RANGE[kind])
    elif category == "oversized" and base == "vec":
        value = draw(st.lists(st.floats(-10, 10), min_size=4, max_size=200))
    else:
        value = draw(st.one_of(*WRONG_TYPE[base if base in WRONG_TYPE else "num"]))
    return path, value


def _rejected(tmp_path, data, mutated_path):
    path = tmp_path / "hostile.toml"
    path.write_text(to_toml(data))
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message and "\n" not in message
    key = message.split("key '")[1].split("'")[0]
    top = _key_text(mutated_path[:1])
    assert key.startswith(top) or (top == "obstacles" and key.startswith("obstacles")), (key, mutated_path)
    return message


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutation=mutations())
def test_a_mutated_leaf_is_rejected_naming_file_and_key(tmp_path, mutation):
    path, value = mutation
    data = _copy(VALID)
    _set(data, path, value)
    if data["vehicle"]["u_min"] == VALID["vehicle"]["u_min"] and path[-1] == "u_max" and isinstance(value, list) \
            and len(value) == 2 and all(isinstance(v, float) and math.isfinite(v) for v in value) \
            and all(v >= lo for v, lo in zip(value, VALID["vehicle"]["u_min"])):
        return   # a u_max above u_min is valid: not a hostile file
    _rejected(tmp_path, data, path)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(where=st.sampled_from([(), ("vehicle",), ("mission",), ("closed_loop",), ("obstacles", 0),
                              ("obstacles", 0, "motion", 0)]),
       key=st.from_regex(r"[a-z][a-z_]{0,12}", fullmatch=True), value=st.integers())
def test_an_unknown_key_is_rejected(tmp_path, where, key, value):
    data = _copy(VALID)
    node = data
    for p in where:
        node = node[p]
    if key in node or key in ("radius",) or (where == ("obstacles", 0) and key in
                                             ("normal", "offset", "scale", "radius")):
        return   # a known key is not a mutation
    node[key] = value
    _rejected(tmp_path, data, where + (key,) if where else (key,))


@pytest.mark.parametrize("required", [("horizon",), ("dt",), ("vehicle",), ("mission",), ("vehicle", "x0"),
                                      ("vehicle", "model"), ("mission", "type"), ("mission", "target"),
                                      ("obstacles", 0, "shape"), ("obstacles", 0, "center"),
                                      ("obstacles", 1, "normal"), ("obstacles", 0, "motion", 0, "step")])
def test_a_missing_required_key_is_rejected(tmp_path, required):
    data = _copy(VALID)
    node = data
    for p in required[:-1]:
        node = node[p]
    del node[required[-1]]
    assert "required" in _rejected(tmp_path, data, required)


@pytest.mark.parametrize("what,change,key", [
    ("too many obstacles", lambda d: d.__setitem__("obstacles", d["obstacles"][:1] * 1001), "obstacles"),
    ("too many motion changes", lambda d: d["obstacles"][0].__setitem__("motion", [{"step": 1, "velocity": [0.0, 0.0]}] * 10001), "obstacles[0].motion"),
    ("huge horizon", lambda d: d.__setitem__("horizon", 10**12), "horizon"),
])
def test_oversized_contents_are_rejected(tmp_path, what, change, key):
    data = _copy(VALID)
    change(data)
    path = tmp_path / "big.toml"
    path.write_text(to_toml(data))
    with pytest.raises(ScenarioError, match=rf"key '{key.replace('[', '.').replace(']', '.')}'") as info:
        load_scenario(path)
    assert str(path) in str(info.value)


def test_an_oversized_file_is_rejected_before_parsing(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(to_toml(VALID) + "# " + "x" * 2_000_000 + "\n")
    with pytest.raises(ScenarioError, match="at most 1000000") as info:
        load_scenario(path)
    assert str(path) in str(info.value)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(blob=st.one_of(st.binary(max_size=300), st.text(max_size=300).map(str.encode)))
def test_garbage_is_a_scenario_error_never_another_exception(tmp_path, blob):
    path = tmp_path / "garbage.toml"
    path.write_bytes(blob)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert str(path) in str(info.value)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(mutation=mutations())
def test_the_cli_exits_2_with_one_line(tmp_path, capsys, mutation):
    path, value = mutation
    data = _copy(VALID)
    _set(data, path, value)
    if path[-1] == "u_max":
        return
    file = tmp_path / "cli.toml"
    file.write_text(to_toml(data))
    assert main(["solve", str(file)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(file) in err and "Traceback" not in err


# -- issue 16 (5): file types, nesting depth and key-path bombs ------------------------------

from ocp.safe_read import MAX_DEPTH, MAX_KEY_PARTS, prescan  # noqa: E402


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@example(depth=MAX_DEPTH, opener="[", key_parts=MAX_KEY_PARTS, header_parts=0)
@example(depth=MAX_DEPTH + 1, opener="[", key_parts=1, header_parts=0)
@example(depth=MAX_DEPTH // 2, opener="[{ k = ", key_parts=1, header_parts=0)
@example(depth=MAX_DEPTH // 2 + 1, opener="[{ k = ", key_parts=1, header_parts=0)
@example(depth=10, opener="{ k = ", key_parts=12, header_parts=10)
@example(depth=10, opener="{ k = ", key_parts=13, header_parts=10)
@given(depth=st.integers(1, 3 * MAX_DEPTH), opener=st.sampled_from(["[", "{ k = ", "[{ k = "]),
       key_parts=st.integers(1, 3 * MAX_KEY_PARTS), header_parts=st.integers(0, MAX_KEY_PARTS + 4))
def test_depth_and_key_path_are_limited_and_nothing_within_the_limits_is_refused(tmp_path, depth, opener, key_parts,
                                                                                 header_parts):
    closer = {"[": "]", "{ k = ": " }", "[{ k = ": " }]"}[opener]
    header = f"[{'.'.join(['h'] * header_parts)}]\n" if header_parts else ""
    key = ".".join(["k"] * key_parts)
    text = f"{header}{key} = {opener * depth}1{closer * depth}\n" if opener != "[" else \
        f"{header}{key} = {opener * depth}{closer * depth}\n"
    levels = depth * (2 if opener == "[{ k = " else 1)
    path_parts = header_parts + key_parts + (depth if opener != "[" else 0)  # the innermost k's full path
    path = tmp_path / "bomb.toml"
    path.write_text(text)
    if levels <= MAX_DEPTH and path_parts <= MAX_KEY_PARTS:
        prescan(text)  # accepted: tomllib parses it; the scenario check then refuses the unknown key
        tomllib.loads(text)
        with pytest.raises(ScenarioError, match="unknown key"):
            load_scenario(path)
    else:
        with pytest.raises(ScenarioError, match="key '<toml>'.*(nested more than|more than 32)") as info:
            load_scenario(path)
        assert str(path) in str(info.value)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(alphabet="[]{}=,.\"'#\n ab1", max_size=400))
def test_token_soup_is_a_scenario_error_never_a_crash(tmp_path, text):
    """The pre-scan is not a parser: on any mix of TOML's structural characters it either refuses
    the text or hands it to tomllib; only ScenarioError ever leaves the loader."""
    path = tmp_path / "soup.toml"
    path.write_text(text)
    with pytest.raises(ScenarioError):
        load_scenario(path)


@pytest.mark.parametrize("kind", ["fifo", "directory", "dev_null_link", "dangling_link", "link_to_regular"])
def test_only_a_regular_file_or_a_symlink_to_one_is_read(tmp_path, kind):
    target = tmp_path / "ok.toml"
    target.write_text(to_toml(VALID))
    path = tmp_path / f"{kind}.toml"
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "directory":
        path.mkdir()
    else:
        path.symlink_to({"dev_null_link": "/dev/null", "dangling_link": str(tmp_path / "none"),
                         "link_to_regular": str(target)}[kind])
    if kind == "link_to_regular":
        assert load_scenario(path).name == "fuzz"
        return
    with pytest.raises(ScenarioError, match="key '<file>'") as info:
        load_scenario(path)
    assert str(path) in str(info.value)
