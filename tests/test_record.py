"""``drafting.core.record``: value classes that behave as ``@dataclass(frozen=True, slots=True)``.

Examples for each behaviour the code base relies on (init, defaults, :func:`field` options,
``__post_init__``, :func:`replace`, :func:`fields`, equality, hashing, ``repr``,
``__match_args__``, slots, the frozen guard, pickling and copying, what the class body keeps,
what the decorator rejects); hypothesis properties comparing record classes with their
``dataclasses`` twins on random field values; and guards that the start-up saving stays: the
build path loads neither ``dataclasses`` nor the other heavy standard modules it avoids, and a
record class compiles one function of its own (``__init__``), not six.
"""

from __future__ import annotations

import ast
import copy
import dataclasses
import json
import math
import pickle
import subprocess
import sys
import types
import typing
from pathlib import Path
from typing import Any, ClassVar

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drafting.core import record as record_module
from drafting.core.record import FrozenInstanceError, field, fields, record, replace

ROOT = Path(__file__).resolve().parents[1]
PROJECT = ("drafting", "constructions", "plates")

# ----------------------------------------------------------------------------------------------
# classes under test (at module level: pickle finds classes by module and qualified name)


@record
class Pair:
    x: Any
    y: Any = 0


@record
class OtherPair:
    """The same fields as :class:`Pair`, another class."""

    x: Any
    y: Any = 0


@record
class Seg:
    """A derived field: not in ``__init__``, set by ``__post_init__``, out of eq and repr."""

    p: float
    q: float
    length: float = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        if self.p == self.q:
            raise ValueError(f"a segment needs two distinct ends, got {self.p} twice")
        object.__setattr__(self, "length", abs(self.q - self.p))


@record
class Options:
    a: Any
    shown: Any = "s"
    hidden: Any = field(default="h", repr=False)
    loose: Any = field(default="l", compare=False)
    made: list[Any] = field(default_factory=list, compare=False)
    fixed: int = field(init=False, default=7)
    built: tuple[Any, ...] = field(init=False, default_factory=tuple)


@record
class Behaved:
    """A class body with everything but fields: all of it must survive the decorator."""

    v: int
    UNIT: ClassVar[str] = "mm"
    PLAIN = 3  # not annotated: a class attribute, not a field
    #: ``typing.ClassVar`` spelled in full is no field either
    counter: typing.ClassVar[int] = 0

    def doubled(self) -> int:
        return 2 * self.v

    @property
    def label(self) -> str:
        return f"{self.v} {self.UNIT}"

    @staticmethod
    def origin() -> Behaved:
        return Behaved(0)

    @classmethod
    def of(cls, text: str) -> Behaved:
        return cls(int(text))

    def __str__(self) -> str:
        return f"<{self.v}>"


@record
class OwnMethods:
    """User-defined ``__eq__`` and ``__repr__`` are kept; the hash is still made from the fields
    (Python set ``__hash__ = None`` for the own ``__eq__``), as dataclasses does when frozen."""

    v: int
    note: str = ""

    def __eq__(self, other: object) -> bool:
        return isinstance(other, OwnMethods) and abs(self.v) == abs(other.v)

    def __repr__(self) -> str:
        return f"own {self.v}"


@record
class OwnInit:
    """A user-defined ``__init__`` is kept (no compiled one)."""

    a: int
    b: int

    def __init__(self, text: str) -> None:
        left, right = text.split(",")
        object.__setattr__(self, "a", int(left))
        object.__setattr__(self, "b", int(right))


@record
class OwnHash:
    v: int

    def __hash__(self) -> int:
        return 42


@record
class Nothing:
    pass


# twins for the property tests: the three ways a record hashes (several compared fields, one, none)


@record
class Many:
    a: Any
    b: Any = 0
    hidden: Any = field(default="h", repr=False)
    loose: Any = field(default="l", compare=False)
    bag: Any = field(default_factory=tuple)


@dataclasses.dataclass(frozen=True, slots=True)
class DcMany:
    a: Any
    b: Any = 0
    hidden: Any = dataclasses.field(default="h", repr=False)
    loose: Any = dataclasses.field(default="l", compare=False)
    bag: Any = dataclasses.field(default_factory=tuple)


@record
class One:
    v: Any
    tag: Any = field(default=0, compare=False)


@dataclasses.dataclass(frozen=True, slots=True)
class DcOne:
    v: Any
    tag: Any = dataclasses.field(default=0, compare=False)


@record
class NoneCompared:
    v: Any = field(compare=False)


@dataclasses.dataclass(frozen=True, slots=True)
class DcNoneCompared:
    v: Any = dataclasses.field(compare=False)


TWINS = [(Many, DcMany), (One, DcOne), (NoneCompared, DcNoneCompared)]
TWIN_IDS = [r.__name__ for r, _ in TWINS]

# ----------------------------------------------------------------------------------------------
# init and defaults


def test_positional_and_keyword_init() -> None:
    assert Pair(1, 2) == Pair(x=1, y=2) == Pair(1, y=2) == Pair(y=2, x=1)
    p = Pair(1, 2)
    assert (p.x, p.y) == (1, 2)


def test_defaults_fill_what_is_not_given() -> None:
    assert Pair(1).y == 0
    o = Options(1)
    assert (o.a, o.shown, o.hidden, o.loose, o.made, o.fixed, o.built) == (1, "s", "h", "l", [], 7, ())


def test_init_rejects_missing_extra_and_unknown_arguments() -> None:
    make: Any = Pair
    with pytest.raises(TypeError, match="missing 1 required positional argument: 'x'"):
        make()
    with pytest.raises(TypeError, match="positional argument"):
        make(1, 2, 3)
    with pytest.raises(TypeError, match="unexpected keyword argument 'z'"):
        make(1, z=3)
    with pytest.raises(TypeError, match="multiple values for argument 'x'"):
        make(1, x=2)


def test_default_factory_makes_a_new_value_per_instance() -> None:
    a, b = Options(1), Options(1)
    assert a.made == [] and a.made is not b.made
    given = ["g"]
    assert Options(1, made=given).made is given
    # a plain default is the one object, as with dataclasses
    assert Options(1).shown is Options(2).shown


def test_init_false_fields_are_set_from_their_default_or_factory() -> None:
    o = Options(1)
    assert o.fixed == 7 and o.built == ()
    make: Any = Options
    with pytest.raises(TypeError, match="unexpected keyword argument 'fixed'"):
        make(1, fixed=8)


def test_post_init_sets_a_derived_field_and_may_reject() -> None:
    s = Seg(1.0, 4.0)
    assert s.length == 3.0
    make: Any = Seg
    with pytest.raises(TypeError):
        make(1.0, 4.0, 3.0)  # length is not in __init__
    with pytest.raises(ValueError, match="two distinct ends"):
        Seg(2.0, 2.0)


def test_a_class_without_fields() -> None:
    assert Nothing() == Nothing() and hash(Nothing()) == hash(())
    assert repr(Nothing()) == "Nothing()" and Nothing.__dict__["__slots__"] == () and fields(Nothing) == ()


def test_classes_of_one_pattern_share_compiled_init_under_their_own_names() -> None:
    """``__init__`` is compiled once per pattern of field kinds; each class gets its names,
    defaults and factories, and its own name in error messages."""

    @record
    class Left:
        a: int
        b: str = "b"
        c: list[int] = field(default_factory=list)

    @record
    class Right:
        x: float
        y: str = "y"
        z: tuple[int, ...] = field(default_factory=tuple)

    assert Left.__init__.__code__.co_code == Right.__init__.__code__.co_code
    assert Left.__init__.__code__.co_varnames == ("self", "a", "b", "c")
    assert Right.__init__.__code__.co_varnames == ("self", "x", "y", "z")
    kinds = ("p", "p", "pf", "")
    assert kinds in record_module._TEMPLATES
    assert (Left(1).b, Left(1).c, Right(2.0).y, Right(2.0).z) == ("b", [], "y", ())
    assert Left(c=[3], a=1) == Left(1, "b", [3]) and Right(z=(1,), x=1.0).z == (1,)
    make: Any = Right
    with pytest.raises(TypeError, match=r"Right.__init__\(\) got an unexpected keyword argument 'a'"):
        make(1.0, a=2)
    with pytest.raises(TypeError, match=r"Right.__init__\(\) missing 1 required positional argument: 'x'"):
        make()


def test_init_sets_the_slots_of_a_plain_subclass_too() -> None:
    """``__init__`` sets each field through its slot's setter, which a subclass shares."""

    @record
    class Base:
        x: int
        y: str = "y"

    class Sub(Base):
        def total(self) -> str:
            return f"{self.x}{self.y}"

    s = Sub(1)
    assert (s.x, s.y, s.total()) == (1, "y", "1y") and s == Sub(1) and s != Base(1)
    with pytest.raises(FrozenInstanceError):
        s.x = 2  # type: ignore[misc]


def test_init_parameters_are_the_dataclass_ones() -> None:
    import inspect

    @dataclasses.dataclass(frozen=True)
    class Twin:
        a: int
        b: str = "b"

    @record
    class Rec:
        a: int
        b: str = "b"

    def params(cls: type) -> list[tuple[str, Any, Any]]:
        return [(p.name, p.kind, p.default) for p in inspect.signature(cls).parameters.values()]

    assert params(Rec) == params(Twin)


# ----------------------------------------------------------------------------------------------
# field() and fields()


def test_field_with_both_default_and_factory_is_rejected() -> None:
    make: Any = field
    with pytest.raises(ValueError, match="both a default and a default_factory"):
        make(default=1, default_factory=list)


def test_fields_lists_the_fields_in_order_with_their_options() -> None:
    fs = fields(Options)
    assert [f.name for f in fs] == ["a", "shown", "hidden", "loose", "made", "fixed", "built"]
    by = {f.name: f for f in fs}
    assert by["a"].default is record_module.MISSING and by["a"].default_factory is record_module.MISSING
    assert by["shown"].default == "s"
    assert by["made"].default_factory is list
    assert [f.name for f in fs if not f.repr] == ["hidden"]
    assert [f.name for f in fs if not f.compare] == ["loose", "made"]
    assert [f.name for f in fs if not f.init] == ["fixed", "built"]
    assert fields(Options(1)) is fs  # an instance gives its class's fields


def test_fields_of_something_else_is_a_type_error() -> None:
    with pytest.raises(TypeError, match="not a record"):
        fields(object())
    with pytest.raises(TypeError, match="not a record"):
        fields(DcMany)  # a dataclass is not a record


def test_classvar_annotations_are_not_fields() -> None:
    assert [f.name for f in fields(Behaved)] == ["v"]
    assert Behaved.__dict__["__slots__"] == ("v",)
    assert (Behaved.UNIT, Behaved.PLAIN, Behaved.counter) == ("mm", 3, 0)
    assert Behaved(1).UNIT == "mm"


NO_FUTURE_SOURCE = """
from typing import ClassVar

@deco
class C:
    x: int
    k: ClassVar[int] = 1
    bare: ClassVar = 2
"""


def _without_future_annotations(deco: Any) -> Any:
    """Class ``C`` of :data:`NO_FUTURE_SOURCE` compiled without ``from __future__ import
    annotations`` (this file's flag is not inherited): its annotations are objects, not strings."""
    ns: dict[str, Any] = {"deco": deco}
    exec(compile(NO_FUTURE_SOURCE, "<no-future>", "exec", dont_inherit=True), ns)
    return ns["C"]


def test_classvar_objects_are_not_fields_either() -> None:
    """In a module without the ``__future__`` import, ``ClassVar[int]`` is an object."""
    C = _without_future_annotations(record)
    assert "k" not in [f.name for f in fields(C)] and C.k == 1
    assert C(5).x == 5


def test_a_bare_classvar_object_is_not_a_field() -> None:
    dc = _without_future_annotations(dataclasses.dataclass(frozen=True, slots=True))
    assert [f.name for f in dataclasses.fields(dc)] == ["x"]  # the reference
    C = _without_future_annotations(record)
    assert [f.name for f in fields(C)] == ["x"]
    assert C.bare == 2


# ----------------------------------------------------------------------------------------------
# replace()


def test_replace_makes_a_changed_copy() -> None:
    p = Pair(1, 2)
    q = replace(p, y=5)
    assert q == Pair(1, 5) and type(q) is Pair
    assert p == Pair(1, 2)  # unchanged
    assert replace(p) == p and replace(p) is not p
    o = Options(1, made=["m"])
    r = replace(o, a=2)
    assert (r.a, r.shown, r.made, r.fixed) == (2, "s", ["m"], 7)


def test_replace_runs_post_init_again() -> None:
    s = replace(Seg(1.0, 4.0), q=11.0)
    assert s.length == 10.0
    with pytest.raises(ValueError, match="two distinct ends"):
        replace(Seg(1.0, 4.0), q=1.0)


def test_replace_errors() -> None:
    with pytest.raises(ValueError, match="length"):
        replace(Seg(1.0, 4.0), length=2.0)
    with pytest.raises(TypeError, match="no field z"):
        replace(Pair(1), z=3)
    with pytest.raises(TypeError, match="not a record"):
        replace(object())


# ----------------------------------------------------------------------------------------------
# equality, hashing, repr, match


def test_equality_compares_the_compared_fields_of_the_same_class() -> None:
    assert Pair(1, 2) == Pair(1, 2)
    assert Pair(1, 2) != Pair(1, 3) and Pair(1, 2) != Pair(2, 2)
    assert Options(1, loose="x", made=[1]) == Options(1, loose="y", made=[2])  # compare=False
    assert Options(1, hidden="x") != Options(1, hidden="y")  # repr=False is still compared
    assert Seg(1.0, 4.0) == Seg(1.0, 4.0)


def test_equality_with_another_class_is_not_implemented() -> None:
    p = Pair(1, 2)
    for other in (OtherPair(1, 2), (1, 2), None, 1, DcMany(1)):
        assert p.__eq__(other) is NotImplemented
        assert (p == other) is False and (p != other) is True


def test_hash_agrees_with_equality() -> None:
    assert hash(Pair(1, 2)) == hash(Pair(1, 2))
    assert hash(Options(1, loose="x")) == hash(Options(1, loose="y"))
    assert len({Pair(1, 2), Pair(1, 2), Pair(2, 1)}) == 2
    assert {Pair(1, 2): "a"}[Pair(1, 2)] == "a"
    assert hash(1.0) == hash(1) and Pair(1.0) == Pair(1) and hash(Pair(1.0)) == hash(Pair(1))
    assert Pair(-0.0) == Pair(0.0) and hash(Pair(-0.0)) == hash(Pair(0.0))
    with pytest.raises(TypeError, match="unhashable"):
        hash(Pair([1]))


def test_repr_shows_the_repr_fields_under_the_class_name() -> None:
    assert repr(Pair(1, "a")) == "Pair(x=1, y='a')"
    assert repr(Pair(Pair(1), (2.5, -0.0))) == "Pair(x=Pair(x=1, y=0), y=(2.5, -0.0))"
    assert repr(Options(1)) == "Options(a=1, shown='s', loose='l', made=[], fixed=7, built=())"
    assert repr(Seg(1.0, 4.0)) == "Seg(p=1.0, q=4.0)"


def test_match_args_are_the_init_fields() -> None:
    assert Pair.__match_args__ == ("x", "y")
    assert Options.__match_args__ == ("a", "shown", "hidden", "loose", "made")
    assert Seg.__match_args__ == ("p", "q")
    match Seg(1.0, 4.0):
        case Seg(p, q):
            assert (p, q) == (1.0, 4.0)
        case _:
            pytest.fail("Seg(p, q) did not match")
    match Pair(1, 2):
        case Pair(1, y=y):
            assert y == 2
        case _:
            pytest.fail("Pair(1, y=y) did not match")


# ----------------------------------------------------------------------------------------------
# slots and the frozen guard


def test_slots_and_no_instance_dict() -> None:
    assert Pair.__dict__["__slots__"] == ("x", "y")
    assert Options.__dict__["__slots__"] == ("a", "shown", "hidden", "loose", "made", "fixed", "built")
    p = Pair(1)
    assert not hasattr(p, "__dict__")
    # the default lives in __init__; the class attribute is the slot
    assert isinstance(Pair.__dict__["y"], types.MemberDescriptorType)
    assert "__dict__" not in Pair.__dict__ and "__weakref__" not in Pair.__dict__


def test_assigning_a_field_raises_frozen_instance_error() -> None:
    p = Pair(1, 2)
    with pytest.raises(FrozenInstanceError, match="cannot assign to field 'x'"):
        p.x = 5  # type: ignore[misc]
    with pytest.raises(FrozenInstanceError, match="cannot assign to field 'length'"):
        Seg(1.0, 4.0).length = 0.0  # type: ignore[misc]
    assert p == Pair(1, 2)


def test_assigning_a_new_attribute_raises_frozen_instance_error() -> None:
    p: Any = Pair(1, 2)
    with pytest.raises(FrozenInstanceError):
        p.z = 5
    assert not hasattr(p, "z")


def test_deleting_a_field_raises_frozen_instance_error() -> None:
    p = Pair(1, 2)
    with pytest.raises(FrozenInstanceError, match="cannot delete field 'y'"):
        del p.y
    assert p.y == 2


def test_frozen_instance_error_is_an_attribute_error() -> None:
    assert issubclass(FrozenInstanceError, AttributeError)
    p = Pair(1)
    with pytest.raises(AttributeError):
        p.x = 2  # type: ignore[misc]


# ----------------------------------------------------------------------------------------------
# pickle and copy


PROTOCOLS = range(pickle.HIGHEST_PROTOCOL + 1)


@pytest.mark.parametrize("protocol", PROTOCOLS)
def test_pickle_round_trip(protocol: int) -> None:
    for value in (Pair(1, "a"), Options(1, made=["m"]), Seg(1.0, 4.0), Nothing(), Pair(Pair(1), (2,))):
        back = pickle.loads(pickle.dumps(value, protocol))
        assert type(back) is type(value) and back == value and repr(back) == repr(value)
    s = pickle.loads(pickle.dumps(Seg(1.0, 4.0), protocol))
    assert s.length == 3.0  # the derived field travels too (no __init__ runs on loading)
    o = pickle.loads(pickle.dumps(Options(1, loose="x", made=["m"]), protocol))
    assert (o.loose, o.made, o.fixed, o.built) == ("x", ["m"], 7, ())  # the uncompared ones too


def test_copy_and_deepcopy() -> None:
    o = Options((1, [2]), made=["m"])
    shallow, deep = copy.copy(o), copy.deepcopy(o)
    assert shallow == o == deep and type(deep) is Options
    assert shallow.made is o.made and shallow.a is o.a
    assert deep.made == ["m"] and deep.made is not o.made and deep.a[1] is not o.a[1]
    assert copy.deepcopy(Seg(1.0, 4.0)).length == 3.0


def test_code_base_values_cross_processes() -> None:
    """What ``--jobs`` sends to its workers, and kernel values with a derived field."""
    from drafting.core.geometry import Line, Point
    from drafting.sheet.scale import Scale
    from plates.build import Common

    common = Common(Scale(5.0, "1:5"), ("svg", "pdf"), 150, Path("out"), None)
    line = Line(Point(0.0, 0.0, "plan"), Point(3.0, 4.0, "plan"))
    for value in (common, line, Point(1.5, -0.0)):
        back = pickle.loads(pickle.dumps(value))
        assert back == value and repr(back) == repr(value)
    assert pickle.loads(pickle.dumps(line)).direction == (0.6, 0.8)


@record
class Gap:
    a: int
    b: int = field(init=False)  # never set: no __post_init__
    c: int = 3


def test_copying_with_an_unset_field_does_not_shift_the_values() -> None:
    g = Gap(1)
    try:
        c = copy.copy(g)
    except AttributeError:
        return  # refusing, as dataclasses does, is fine
    assert getattr(c, "c", None) == 3 and not hasattr(c, "b")


# ----------------------------------------------------------------------------------------------
# what the class body keeps


def test_class_body_methods_properties_and_attributes_are_kept() -> None:
    b = Behaved(2)
    assert b.doubled() == 4 and b.label == "2 mm" and str(b) == "<2>"
    assert Behaved.origin() == Behaved(0) and Behaved.of("7") == Behaved(7)
    assert Behaved.PLAIN == 3 and "doubled" in Behaved.__dict__
    assert Behaved.__doc__ is not None and Behaved.__doc__.startswith("A class body")
    assert Behaved.__module__ == __name__
    with pytest.raises(AttributeError):
        b.label = "x"  # type: ignore[misc]


def test_user_defined_eq_and_repr_are_kept() -> None:
    assert OwnMethods(1) == OwnMethods(-1)  # the class's own __eq__
    assert repr(OwnMethods(3)) == "own 3"
    # hashable again, from the fields (as a frozen dataclass with its own __eq__)
    assert hash(OwnMethods(1, "n")) == hash((1, "n"))


def test_user_defined_init_is_kept() -> None:
    o = OwnInit("3,4")
    assert (o.a, o.b) == (3, 4) and o == OwnInit("3,4") and repr(o) == "OwnInit(a=3, b=4)"
    assert OwnInit.__init__.__code__.co_filename == __file__


def test_user_defined_hash_is_kept() -> None:
    assert hash(OwnHash(1)) == 42


# ----------------------------------------------------------------------------------------------
# what the decorator rejects


@pytest.mark.parametrize("default", [[], {}, set()], ids=["list", "dict", "set"])
def test_mutable_defaults_are_rejected(default: Any) -> None:
    with pytest.raises(ValueError, match="use default_factory"):

        @record
        class Bad:
            v: Any = default

    with pytest.raises(ValueError, match="use default_factory"):

        @record
        class BadField:
            v: Any = field(default=default)


def test_a_field_without_default_after_one_with_default_is_rejected() -> None:
    with pytest.raises(TypeError, match="non-default field 'b' follows a default field"):

        @record
        class Bad:
            a: int = 1
            b: int  # type: ignore[misc]

    with pytest.raises(TypeError, match="non-default field 'b'"):

        @record
        class BadFactory:
            a: tuple[int, ...] = field(default_factory=tuple)
            b: int  # type: ignore[misc]


def test_an_init_false_field_may_follow_a_default() -> None:
    """As with dataclasses: a field outside ``__init__`` does not count for the order."""

    @record
    class Fine:
        a: int = 1
        b: int = field(init=False)
        c: int = 2

        def __post_init__(self) -> None:
            object.__setattr__(self, "b", self.a + self.c)

    assert Fine().b == 3 and Fine(c=5).b == 6


# ----------------------------------------------------------------------------------------------
# the qualified name


class Outer:
    @record
    class Inner:
        v: int


def test_a_nested_class_keeps_its_qualified_name() -> None:
    assert Outer.Inner.__qualname__ == "Outer.Inner"
    assert repr(Outer.Inner(1)) == "Outer.Inner(v=1)"
    assert Outer.Inner.__init__.__qualname__ == "Outer.Inner.__init__"
    assert pickle.loads(pickle.dumps(Outer.Inner(1))) == Outer.Inner(1)


def test_a_top_level_class_keeps_its_name() -> None:
    assert Pair.__qualname__ == Pair.__name__ == "Pair"
    assert Pair.__init__.__qualname__ == "Pair.__init__"


# ----------------------------------------------------------------------------------------------
# properties: a record class against its dataclass twin

ATOMS = st.one_of(
    st.integers(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, math.nan, math.inf, -math.inf]),  # math.nan: one shared object
    st.text(max_size=6),
)
VALUES = st.recursive(ATOMS, lambda inner: st.tuples(inner, inner) | st.tuples(inner), max_leaves=5)


def _init_names(dc: type) -> list[str]:
    return [f.name for f in dataclasses.fields(dc) if f.init]


def _required(dc: type) -> int:
    missing = dataclasses.MISSING
    return sum(1 for f in dataclasses.fields(dc) if f.default is missing and f.default_factory is missing)


def _args(data: st.DataObject, dc: type) -> list[Any]:
    n = data.draw(st.integers(_required(dc), len(_init_names(dc))))
    return [data.draw(VALUES) for _ in range(n)]


def _same_objects(a: Any, b: Any, names: list[str]) -> bool:
    return all(getattr(a, n) is getattr(b, n) for n in names)


def _renamed(text: str, dc: type, rec: type) -> str:
    """The dataclass's repr under the record's class name (the twins' names differ)."""
    assert text.startswith(dc.__qualname__ + "(")
    return rec.__qualname__ + text[len(dc.__qualname__) :]


@pytest.mark.parametrize(("rec", "dc"), TWINS, ids=TWIN_IDS)
@settings(deadline=None)
@given(data=st.data())
def test_equality_hash_and_repr_agree_with_dataclasses(rec: Any, dc: Any, data: st.DataObject) -> None:
    args = _args(data, dc)
    # the second instance shares some of the first's objects: a nan is equal only to itself, as
    # the tuple comparison of Python 3.11's dataclasses has it (3.13's compares field by field)
    other = [data.draw(st.one_of(st.just(a), VALUES)) for a in args]
    r1, r2, d1, d2 = rec(*args), rec(*other), dc(*args), dc(*other)
    assert (r1 == r2) is (d1 == d2)
    assert (r1 != r2) is (d1 != d2)
    assert (r1 == r1) is (d1 == d1)
    if r1 == r2:
        assert hash(r1) == hash(r2)
    # the very hash of the dataclass: sets and dicts of records iterate as they did before
    assert hash(r1) == hash(d1) and hash(r2) == hash(d2)
    assert repr(r1) == _renamed(repr(d1), dc, rec)
    assert r1.__eq__(d1) is NotImplemented and r1 != d1


@pytest.mark.parametrize(("rec", "dc"), TWINS, ids=TWIN_IDS)
@settings(deadline=None)
@given(data=st.data())
def test_replace_agrees_with_dataclasses(rec: Any, dc: Any, data: st.DataObject) -> None:
    args = _args(data, dc)
    changes = data.draw(st.dictionaries(st.sampled_from(_init_names(dc)), VALUES, max_size=3))
    r, d = replace(rec(*args), **changes), dataclasses.replace(dc(*args), **changes)
    names = [f.name for f in dataclasses.fields(dc)]
    assert _same_objects(r, d, names)
    assert repr(r) == _renamed(repr(d), dc, rec)


@pytest.mark.parametrize(("rec", "dc"), TWINS, ids=TWIN_IDS)
@settings(deadline=None)
@given(data=st.data(), protocol=st.sampled_from(PROTOCOLS))
def test_pickle_and_copy_agree_with_dataclasses(
    rec: Any, dc: Any, data: st.DataObject, protocol: int
) -> None:
    args = _args(data, dc)
    r, d = rec(*args), dc(*args)
    rp, dp = pickle.loads(pickle.dumps(r, protocol)), pickle.loads(pickle.dumps(d, protocol))
    assert type(rp) is rec
    assert (rp == r) is (dp == d)  # a pickled nan is a new object: unequal in both
    assert repr(rp) == repr(r) == _renamed(repr(dp), dc, rec)  # -0.0 stays -0.0
    if rp == r:
        assert hash(rp) == hash(r)
    names = [f.name for f in dataclasses.fields(dc)]
    assert _same_objects(copy.copy(r), r, names)
    rd, dd = copy.deepcopy(r), copy.deepcopy(d)
    assert (rd == r) is (dd == d) and repr(rd) == repr(r)


# ----------------------------------------------------------------------------------------------
# the start-up saving stays


def _project_files() -> list[Path]:
    return sorted(
        p for pkg in PROJECT for p in (ROOT / pkg).rglob("*.py") if "out" not in p.relative_to(ROOT).parts
    )


def _imports_dataclasses(path: Path) -> bool:
    text = path.read_text(encoding="utf-8")
    if "dataclasses" not in text:  # parse only the candidates (fast)
        return False
    tree = ast.parse(text, filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import) and any(a.name == "dataclasses" for a in node.names):
            return True
        if isinstance(node, ast.ImportFrom) and node.module == "dataclasses" and not node.level:
            return True
    return False


def _on_dataclasses() -> set[str]:
    files = _project_files()
    assert len(files) > 50 and ROOT / "drafting" / "core" / "record.py" in files
    return {p.relative_to(ROOT).as_posix() for p in files if _imports_dataclasses(p)}


def test_no_project_module_imports_dataclasses() -> None:
    assert _on_dataclasses() == set()


#: standard modules the build path keeps off: ``dataclasses`` (``record`` replaces it) and what
#: it drags in (``inspect``, with ``ast``, ``dis``, ``tokenize``); ``pkgutil`` (the registry
#: lists packages itself) and ``secrets`` (output temp names): each costs several ms cold
HEAVY = ("dataclasses", "inspect", "ast", "dis", "tokenize", "pkgutil", "secrets")
#: what reportlab, a PDF dependency, loads for itself
REPORTLAB_OWN = {"inspect", "ast", "dis", "tokenize"}

PROBE = """
import json, sys
HEAVY = {heavy!r}
import plates.cli, plates.build, drafting.render.svg, drafting.render.pdf
import constructions.hashish_shebl.construction
seen = {{"import": sorted(m for m in HEAVY if m in sys.modules)}}
from plates.cli import main
for fmt in ("svg", "pdf"):
    for name in ("hashish-shebl", "abdel-messih-map-net"):
        if main(["build", name, "--format", fmt, "--out", {out!r}]) != 0:
            raise SystemExit(f"build {{name}} --format {{fmt}} failed")
    seen[fmt] = sorted(m for m in HEAVY + ("cairosvg", "cairocffi", "reportlab") if m in sys.modules)
print(json.dumps(seen))
"""


def test_the_build_path_loads_no_dataclasses_nor_other_heavy_modules(tmp_path: Path) -> None:
    """In a fresh process: importing the CLI, the build, both renderers and a construction, then
    building two plates to SVG, then to PDF, and looking at ``sys.modules`` after each."""
    code = PROBE.format(heavy=HEAVY, out=str(tmp_path))
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    seen = json.loads(proc.stdout.strip().splitlines()[-1])
    assert {p.name for p in tmp_path.iterdir()} >= {"hashish-shebl.svg", "abdel-messih-map-net.pdf"}
    assert seen["import"] == []
    assert seen["svg"] == []  # nor the PDF and PNG libraries
    assert set(seen["pdf"]) - REPORTLAB_OWN == {"reportlab"}


def test_a_record_class_compiles_only_its_init() -> None:
    """Every other method a record class gets is a closure over one shared code object; only
    ``__init__`` is compiled for the class. Checked on two fresh classes and on kernel ones."""
    from drafting.core.geometry import Line, Point
    from drafting.sheet.scale import Scale

    @record
    class A:
        u: int
        v: str = ""

    @record
    class B:
        w: float

    own = {
        name
        for name, f in vars(A).items()
        if isinstance(f, types.FunctionType) and f.__code__ is not getattr(B, name).__code__
    }
    assert own == {"__init__"}
    generated = {n for n, f in vars(A).items() if isinstance(f, types.FunctionType)} - {"__init__"}
    assert {"__eq__", "__hash__", "__repr__", "__setattr__", "__delattr__"} <= generated
    for cls in (Point, Line, Scale):
        for name in generated:
            assert getattr(cls, name).__code__ is getattr(A, name).__code__, (cls, name)
        assert cls.__init__.__code__ is not A.__init__.__code__
