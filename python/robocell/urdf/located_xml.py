"""A tiny line-tracking XML tree for URDF: every element knows its line, column and path.

The reader refuses DTDs and entities (XML 1.0 §2.8, §4.2: the way XML bombs and
external-entity reads get in) and bounds depth and element count (docs/limits.md).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from xml.parsers import expat

from robocell.errors import ModelError


@dataclass
class _Element:
    tag: str
    attrib: dict[str, str]
    line: int
    column: int
    path: str
    children: list[_Element] = field(default_factory=list)

    def find(self, tag: str) -> _Element | None:
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag: str) -> Iterator[_Element]:
        return (c for c in self.children if c.tag == tag)


def _element_path(parent: _Element | None, tag: str, attrib: dict[str, str]) -> str:
    step = f"{tag}[@name='{attrib['name']}']" if "name" in attrib else tag
    return step if parent is None else f"{parent.path}/{step}"


#: Deepest element nesting and most elements of a URDF (docs/limits.md); a real
#: URDF nests 4 levels and has a few hundred elements.
MAX_XML_DEPTH = 128
MAX_XML_ELEMENTS = 1_000_000


class _Refused(Exception):
    """A construct the reader refuses (DTD, entity, limit), raised from expat callbacks."""


def _parse_xml(text: bytes, file: str) -> _Element:
    """Parse XML into `_Element`s that know their line and column (1-based).

    Like the PNML reader, a DOCTYPE (and with it every entity declaration, internal or
    external) is refused: a URDF needs none, and entities are how XML bombs and
    external-entity reads (XXE) get in. Depth and element count are bounded.
    """
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    stack: list[_Element] = []
    root: list[_Element] = []
    count = [0]

    def refuse(message: str) -> None:
        raise _Refused(parser.CurrentLineNumber, parser.CurrentColumnNumber + 1, message)

    def doctype(*_: object) -> None:
        refuse("a DOCTYPE is not allowed in a URDF (DTDs and entities are refused)")

    def entity(*_: object) -> None:
        refuse("entity declarations are not allowed in a URDF")

    def external(*_: object) -> int:
        refuse("external entities are not allowed in a URDF")
        return 0

    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    parser.ExternalEntityRefHandler = external

    def start(tag: str, attrib: dict[str, str]) -> None:
        count[0] += 1
        if len(stack) >= MAX_XML_DEPTH:
            refuse(f"elements are nested more than {MAX_XML_DEPTH} levels deep; the limit is {MAX_XML_DEPTH}")
        if count[0] > MAX_XML_ELEMENTS:
            refuse(f"more than {MAX_XML_ELEMENTS} elements; the limit is {MAX_XML_ELEMENTS}")
        parent = stack[-1] if stack else None
        el = _Element(
            tag,
            attrib,
            parser.CurrentLineNumber,
            parser.CurrentColumnNumber + 1,
            _element_path(parent, tag, attrib),
        )
        if parent is None:
            root.append(el)
        else:
            parent.children.append(el)
        stack.append(el)

    def end(tag: str) -> None:
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(text, True)
    except _Refused as e:
        line, col, message = e.args
        raise ModelError(f"{file}:{line}:{col}: {message}", file=file, line=line, column=col) from None
    except expat.ExpatError as e:
        msg = expat.ErrorString(e.code)
        col = e.offset + 1
        raise ModelError(
            f"{file}:{e.lineno}:{col}: not well-formed XML: {msg} (line {e.lineno}, column {col}); "
            "a URDF must be one well-formed <robot> document",
            file=file,
            line=e.lineno,
            column=col,
        ) from None
    if not root:
        raise ModelError(f"{file}: no <robot> element", file=file)
    return root[0]


def error(file: str, el: _Element | None, message: str) -> ModelError:
    """A ``ModelError`` at ``el``: ``file:line:col: at `robot/joint[@name='j2']`: message``."""
    if el is None:
        return ModelError(f"{file}: {message}", file=file)
    return ModelError(
        f"{file}:{el.line}:{el.column}: at `{el.path}`: {message}",
        file=file,
        line=el.line,
        column=el.column,
        path=el.path,
    )


def where(file: str, el: _Element) -> str:
    """``file:line:col: at `path`:`` — the prefix of a located note about ``el``."""
    return f"{file}:{el.line}:{el.column}: at `{el.path}`:"


Element = _Element
parse_xml = _parse_xml
