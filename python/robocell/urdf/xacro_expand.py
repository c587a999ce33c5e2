"""``.xacro`` files: expanded to URDF by the ``xacro`` package (ROS's own macro processor,
on PyPI; the optional extra ``robocell[urdf]``).

``$(find PKG)`` is answered by :func:`robocell.urdf.package.find_package` (the file's
ancestors and ``ROS_PACKAGE_PATH``) instead of a ROS installation's package index, and
``mappings`` are xacro's ``name:=value`` arguments.
"""

from __future__ import annotations

from pathlib import Path

from robocell.errors import ModelError
from robocell.urdf.package import find_package


def expand_xacro(path: Path, mappings: dict[str, str] | None = None) -> bytes:
    """The URDF text xacro makes of ``path``; errors as :class:`ModelError` naming the file."""
    try:
        import xacro
        from xacro import substitution_args
    except ImportError:
        raise ModelError(
            f"{path}: a .xacro file needs the `xacro` package to be expanded: pip install "
            "'robocell[urdf]' (or pip install xacro), or expand it first "
            "(`xacro file.urdf.xacro > file.urdf`)",
            file=str(path),
        ) from None

    def find(pkg: str) -> str:
        found = find_package(pkg, path)
        if found is None:
            raise ModelError(
                f"{path}: $(find {pkg}): no folder `{pkg}` above the file or in ROS_PACKAGE_PATH",
                file=str(path),
            )
        return str(found)

    saved = substitution_args._eval_find
    substitution_args._eval_find = find
    try:
        doc = xacro.process_file(str(path), mappings=dict(mappings or {}))
        return doc.toxml(encoding="utf-8")
    except ModelError:
        raise
    except Exception as e:  # xacro raises XacroException, NameError, ExpatError …
        raise ModelError(f"{path}: xacro could not expand the file: {e}", file=str(path)) from None
    finally:
        substitution_args._eval_find = saved
