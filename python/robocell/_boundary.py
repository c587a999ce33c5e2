"""The Python API's one contract at its boundary (docs/limits.md, STYLE habit 4).

Bad input to any public entry point raises a :class:`robocell.errors.RobocellError`
that also extends ``ValueError`` (:class:`InputError`) or ``TypeError``
(:class:`ArgumentTypeError`) — never a bare ``OverflowError``, ``IndexError`` or
``AttributeError`` from a conversion deep inside. :func:`guard` wraps every public
function and method of a module's ``__all__`` once, at import:

- complex numbers and arrays are refused (numpy would silently drop the imaginary
  part when converting to float64);
- an ``int`` parameter is a count or an index: negative or beyond 64 bits is refused
  with the parameter's name (PyO3 would raise ``OverflowError`` converting to usize);
- what still escapes a call as ``OverflowError``/``IndexError``/``ValueError`` (numpy's
  conversions) becomes an :class:`InputError`, a ``TypeError``/``AttributeError`` an
  :class:`ArgumentTypeError`,
  with the entry point's name and the original as ``__cause__``.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from robocell.errors import ArgumentTypeError, InputError, RobocellError

_MARK = "__robocell_guarded__"
_INT_NAMES = ("int", "int | None", "Optional[int]", "None | int")


def _clip(text: object, limit: int = 160) -> str:
    s = str(text)
    return s if len(s) <= limit else s[: limit - 1] + "…"


def _is_complex(value: Any, depth: int = 0) -> bool:
    if isinstance(value, complex) or (isinstance(value, np.generic) and np.iscomplexobj(value)):
        return True
    if isinstance(value, np.ndarray):
        return value.dtype.kind == "c"
    if isinstance(value, (list, tuple)) and depth < 4:
        return any(_is_complex(v, depth + 1) for v in value[:10_000])
    return False


def _plain(values: Iterable[Any]) -> bool:
    """True when no value can break the contract: no complex value, no negative or
    beyond-64-bit integer (what :func:`_check_arguments` would refuse, or accept only
    for parameters that are not counts)."""
    for v in values:
        t = type(v)
        if t is float or t is str or t is bool or v is None:
            continue
        if t is int:
            if v < 0 or v >= 2**63:
                return False
        elif t is np.ndarray:
            if v.dtype.kind == "c":
                return False
        elif _is_complex(v) or isinstance(v, (int, np.integer)):
            return False
    return True


def _int_params(fn: Callable[..., Any]) -> tuple[inspect.Signature | None, frozenset[str]]:
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return None, frozenset()
    ints = frozenset(
        name
        for name, p in sig.parameters.items()
        if isinstance(p.annotation, str) and p.annotation in _INT_NAMES
    ) | frozenset(name for name, p in sig.parameters.items() if p.annotation is int)
    return sig, ints


def _check_arguments(
    where: str,
    sig: inspect.Signature | None,
    ints: frozenset[str],
    args: tuple[Any, ...],
    kwargs: dict[str, Any],
) -> None:
    if sig is not None:
        try:
            bound = sig.bind(*args, **kwargs)
        except TypeError as err:
            raise ArgumentTypeError(f"{where}: {err}") from None
        items: Iterable[tuple[str, Any]] = bound.arguments.items()
    else:
        items = [(f"argument {i + 1}", a) for i, a in enumerate(args)] + list(kwargs.items())
    for name, value in items:
        if name == "self" or name == "cls":
            continue
        if _is_complex(value):
            raise InputError(f"{where}: `{name}` is complex; robocell works with real numbers (SI units)")
        if name in ints and isinstance(value, (int, np.integer)) and not isinstance(value, bool):
            if value < 0:
                raise InputError(f"{where}: `{name}` = {value} must be ≥ 0")
            if value >= 2**63:
                raise InputError(f"{where}: `{name}` = {_clip(value, 40)} is too large (at most 2**63 − 1)")


def checked(fn: Callable[..., Any], where: str) -> Callable[..., Any]:
    """``fn`` with the boundary contract; ``where`` names it in messages."""
    if getattr(fn, _MARK, False):
        return fn
    sig, ints = _int_params(fn)

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        # Binding the signature costs microseconds on every call (internal calls too):
        # only arguments that could break the contract are bound and named.
        if not _plain(args) or (kwargs and not _plain(kwargs.values())):
            _check_arguments(where, sig, ints, args, kwargs)
        try:
            return fn(*args, **kwargs)
        except RobocellError:
            raise
        except (OverflowError, IndexError) as err:
            raise InputError(f"{where}: a value is out of range: {_clip(err)}") from err
        except ValueError as err:  # numpy's conversions: "could not convert string to float" …
            raise InputError(f"{where}: {_clip(err)}") from err
        except (TypeError, AttributeError) as err:
            raise ArgumentTypeError(f"{where}: an argument has the wrong type: {_clip(err)}") from err

    setattr(wrapper, _MARK, True)
    return wrapper


def _guard_class(cls: type, prefix: str) -> None:
    # A dataclass's __init__ is a record's (results built by robocell itself): left as is.
    entry = ("__init__", "__call__") if not hasattr(cls, "__dataclass_fields__") else ("__call__",)
    for name, attr in list(vars(cls).items()):
        if name.startswith("_") and name not in entry:
            continue
        where = f"{prefix}{cls.__name__}.{name}" if name != "__init__" else f"{prefix}{cls.__name__}"
        if isinstance(attr, staticmethod):
            setattr(cls, name, staticmethod(checked(attr.__func__, where)))
        elif isinstance(attr, classmethod):
            setattr(cls, name, classmethod(checked(attr.__func__, where)))
        elif inspect.isfunction(attr):
            setattr(cls, name, checked(attr, where))


def guard(namespace: dict[str, Any], names: Iterable[str], prefix: str = "") -> None:
    """Wrap every public function and class method among ``names`` in ``namespace``."""
    for name in names:
        obj = namespace.get(name)
        if (
            inspect.isclass(obj)
            and obj.__module__.startswith("robocell")
            and not issubclass(obj, BaseException)
        ):
            if _MARK in vars(obj) or _is_pydantic(obj):
                continue
            _guard_class(obj, prefix)
            setattr(obj, _MARK, True)
        elif inspect.isfunction(obj) and obj.__module__.startswith("robocell"):
            namespace[name] = checked(obj, f"{prefix}{name}")


def _is_pydantic(cls: type) -> bool:
    return any(b.__module__.startswith("pydantic") for b in cls.__mro__[1:])
