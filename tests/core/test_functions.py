"""Attractive functions by name: built-ins, module:attr references, callables; checked once; pickled by reference."""

from __future__ import annotations

import math
import pickle
import sys
import textwrap

import numpy as np
import pytest

from odgpf_sumo.config import AttractiveKind, Config
from odgpf_sumo.core.functions import BUILTIN_FUNCTIONS, PROBE_DEG, FunctionError, resolve_functions
from odgpf_sumo.core.geometry import Boxes
from odgpf_sumo.core.perception import Perception
from odgpf_sumo.core.sections import CoreSections
from odgpf_sumo.errors import UserError

USER_MODULE = """
import numpy as np

def steep(delta_deg):
    return 3.0 * delta_deg

def wrong_shape(delta_deg):
    return delta_deg[:-1]

def gives_nan(delta_deg):
    return np.where(delta_deg > 90.0, np.nan, delta_deg)

def raises(delta_deg):
    raise RuntimeError("no")

not_callable = 3.0
"""


@pytest.fixture()
def user_module(tmp_path, monkeypatch):
    name = f"odgpf_user_{abs(hash(str(tmp_path))) % 10**8}"
    (tmp_path / f"{name}.py").write_text(textwrap.dedent(USER_MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    yield name
    sys.modules.pop(name, None)


def steep_here(delta_deg):
    return 2.5 * delta_deg


def test_builtins_run_in_their_order_then_the_users_in_the_given_one(user_module):
    functions = resolve_functions(["modified", f"{user_module}:steep", steep_here, "linear"])
    assert [f.name for f in functions] == ["linear", "modified", "steep", "steep_here"]
    assert [f.builtin for f in functions[:2]] == [AttractiveKind.LINEAR, AttractiveKind.MODIFIED]
    assert functions[2].reference == f"{user_module}:steep" and functions[2].source_sha256
    assert functions[3].reference == f"{__name__}:steep_here"
    assert [f.name for f in resolve_functions("all")] == list(BUILTIN_FUNCTIONS)
    assert [f.name for f in resolve_functions("linear, Parabola,linear")] == ["linear", "parabola"]


def test_names_come_from_the_mapping_or_the_prefix(user_module):
    functions = resolve_functions({"mine": steep_here, "other": f"{user_module}:steep"})
    assert [f.name for f in functions] == ["mine", "other"]
    (renamed,) = resolve_functions([f"fast={user_module}:steep"])
    assert renamed.name == "fast" and renamed.entry == f"fast={user_module}:steep"
    (plain,) = resolve_functions([f"{user_module}:steep"])
    assert plain.entry == f"{user_module}:steep"


@pytest.mark.parametrize("entry, fragment", [
    ("cubic", "unknown function 'cubic'"),
    ("no_such_module_xyz:f", "cannot import module no_such_module_xyz"),
    ("{m}:missing", "has no attribute missing"),
    ("{m}:not_callable", "not_callable is not callable"),
    ("{m}:wrong_shape", "returned shape (3600,) for an input of shape (3601,)"),
    ("{m}:gives_nan", "not a finite number) at |delta theta| = 90.1 deg"),
    ("{m}:raises", "raised RuntimeError: no"),
    ("linear={m}:steep", "is a built-in's"),
])
def test_bad_functions_are_one_line_errors(user_module, entry, fragment):
    with pytest.raises(FunctionError) as err:
        resolve_functions([entry.format(m=user_module)])
    assert fragment in str(err.value) and "\n" not in str(err.value)
    assert isinstance(err.value, UserError)


def test_callables_need_a_usable_unique_name_and_for_workers_a_reference():
    with pytest.raises(FunctionError, match="not a Python identifier"):
        resolve_functions([lambda d: d])
    assert resolve_functions({"lam": lambda d: d})[0].name == "lam"
    with pytest.raises(FunctionError, match="two functions are named 'steep_here'"):
        resolve_functions([steep_here, steep_here])

    def local(delta_deg):
        return delta_deg

    assert resolve_functions([local])[0].reference is None
    with pytest.raises(FunctionError, match="workers import it by reference"):
        resolve_functions([local], for_workers=True)
    assert resolve_functions([steep_here], for_workers=True)[0].reference


def test_a_function_travels_by_reference(user_module):
    (f,) = resolve_functions([f"{user_module}:steep"])
    copy = pickle.loads(pickle.dumps(f))
    assert copy == f and copy.func is None
    assert np.array_equal(copy.evaluate(PROBE_DEG), 3.0 * PROBE_DEG)


def test_a_worker_refuses_a_changed_module(user_module, tmp_path):
    from odgpf_sumo.core import functions

    (f,) = resolve_functions([f"{user_module}:steep"])
    copy = pickle.loads(pickle.dumps(f))
    (tmp_path / f"{user_module}.py").write_text(textwrap.dedent(USER_MODULE) + "\n# edited\n")
    functions._CACHE.pop(copy.reference, None)
    with pytest.raises(FunctionError, match="changed since the batch started"):
        copy.evaluate(PROBE_DEG)


def random_scene(rng, n):
    return Boxes.of(rng.uniform(-60, 60, n), rng.uniform(-12, 12, n), rng.uniform(-math.pi, math.pi, n),
                    rng.uniform(3.0, 12.0, n), rng.uniform(1.5, 2.6, n))


def test_a_user_function_steers_like_the_builtin_it_copies():
    def linear_copy(delta_deg):
        return 1.8 * delta_deg  # Eq. 6 with the default gamma_l: the same arithmetic as the kernel

    builtin, (user,) = Perception.of(AttractiveKind.LINEAR, CoreSections.of(Config())), resolve_functions([linear_copy])
    mine = Perception.of(user, CoreSections.of(Config()))
    assert mine.name == "linear_copy" and builtin.name == "linear"
    rng = np.random.default_rng(5)
    for i in range(40):
        others = random_scene(rng, int(rng.integers(1, 10))) if i else Boxes.empty()
        target = float(rng.uniform(-40, 40))
        step = mine.step(0.3, -0.2, 0.05, others, target)
        assert step == builtin.step(0.3, -0.2, 0.05, others, target)
        gap, obstacles, field = mine.detailed(0.3, -0.2, 0.05, others, target)
        assert step == (gap, len(obstacles), field.chosen_deg)
