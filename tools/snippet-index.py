#!/usr/bin/env python3
"""Writes the snippet tables of README.md and docs/snippets.md from the snippets' headers.

usage: tools/snippet-index.py           rewrite the generated blocks
       tools/snippet-index.py --check   exit 1 if a block differs from what the headers give
                                        (test snippet_index), or a header breaks the template

The blocks (between `<!-- NAME:begin -->` and `<!-- NAME:end -->`, as tools/mdblock.py writes them):
  README.md          snippets      each snippet, its summary line and its entry points
  docs/snippets.md   snippets      each snippet's `use:` signatures, without types
  docs/snippets.md   requirements  the `requires:` lines: #version per target, GLSL ES, and what
                                   needs more (tested by tests/snippets/requirements.py)
  docs/snippets.md   options       every option with its default
Every shaders/include/texfilter/*.glsl is read (tools/snippet_header.py), so a new snippet that
follows the header template appears without editing this script. Standard library only.
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdblock  # noqa: E402
import snippet_header as sh  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
VULKAN_FLOOR, OPENGL_FLOOR = 140, 330  # glslangValidator -V / -G refuse older #versions


def link(s, base):
    return f"[`{s.file}`]({base}shaders/include/texfilter/{s.file})"


def readme_table(snippets):
    rows = ["| snippet | what | entry points |", "| --- | --- | --- |"]
    for s in snippets:
        rows.append(f"| {link(s, '')} | {s.summary} | {', '.join(f'`{n}`' for n in s.entry_names())} |")
    return "\n".join(rows) + "\n"


def docs_table(snippets):
    rows = ["| snippet | entry points (`[ ]`: optional trailing arguments, an overload each) |", "| --- | --- |"]
    for s in snippets:
        shorts = []
        for u in s.uses:
            if u.short() not in shorts:
                shorts.append(u.short())
        rows.append(f"| {link(s, '../')} | {'<br>'.join(f'`{x}`' for x in shorts)} |")
    return "\n".join(rows) + "\n"


def needs(r):
    parts = []
    if r.fragment:
        parts.append("fragment stage")
    if r.glsl:
        parts.append(f"GLSL {r.glsl}")
    if r.es == "none":
        parts.append("no GLSL ES")
    elif r.es:
        parts.append(f"GLSL ES {r.es}")
    if r.vulkan:
        spirv = {"1.1": "1.3", "1.2": "1.5", "1.3": "1.6"}.get(r.vulkan, "?")
        parts.append(f"Vulkan {r.vulkan} (SPIR-V {spirv})")
    parts += [f"`#extension {e} : require`" for e in r.extensions]
    return ", ".join(parts) + (f" ({r.why})" if r.why else "")


def requirements_table(snippets):
    rows = ["| snippet | `#version` | Vulkan (`-V`) | OpenGL (`-G`) | GLSL ES | because of | needing more |",
            "| --- | ---: | ---: | ---: | --- | --- | --- |"]
    for s in snippets:
        b = s.base
        es = "no" if b.es == "none" else f"{b.es} es"
        more = []
        for r in s.requirements:
            if r.subjects:
                more.append(f"{', '.join(f'`{x}`' for x in r.subjects)}: {needs(r)}")
        rows.append(f"| `{s.file}` | {b.glsl} | {max(b.glsl, VULKAN_FLOOR)} | {max(b.glsl, OPENGL_FLOOR)} | {es} "
                    f"| {b.why} | {'<br>'.join(more)} |")
    return "\n".join(rows) + "\n"


def options_table(snippets):
    rows = ["| option | snippet | default | what |", "| --- | --- | --- | --- |"]
    for s in snippets:
        for o in s.options:
            default = "off (a flag)" if o.flag else f"`{o.default}`"
            rows.append(f"| `{o.name}` | `{s.file}` | {default} | {o.text} |")
    return "\n".join(rows) + "\n"


def blocks(snippets):
    readme = os.path.join(ROOT, "README.md")
    docs = os.path.join(ROOT, "docs", "snippets.md")
    return [(readme, "snippets", readme_table(snippets)), (docs, "snippets", docs_table(snippets)),
            (docs, "requirements", requirements_table(snippets)), (docs, "options", options_table(snippets))]


def current_block(path, name):
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    a = text.find(begin)
    b = text.find(end, a + len(begin)) if a >= 0 else -1
    return None if a < 0 or b < 0 else text[a + len(begin) : b]


def main(argv):
    check = argv == ["--check"]
    if argv and not check:
        print(__doc__, file=sys.stderr)
        return 2
    snippets = sh.all_snippets()
    errors = [e for s in snippets for e in s.errors]
    if errors:
        print("snippet-index: headers that do not follow the template (docs/snippets.md, 'Writing a snippet'):",
              file=sys.stderr)
        print("\n".join("  " + e for e in errors), file=sys.stderr)
        return 1
    stale = 0
    for path, name, block in blocks(snippets):
        rel = os.path.relpath(path, ROOT)
        if check:
            have = current_block(path, name)
            if have is None:
                print(f"snippet-index: {rel}: no <!-- {name}:begin/end --> markers", file=sys.stderr)
                stale += 1
            elif have != block:
                print(f"snippet-index: {rel}: block '{name}' is out of date: run tools/snippet-index.py",
                      file=sys.stderr)
                stale += 1
        else:
            mdblock.replace_block(path, name, block)
            print(f"snippet-index: {rel}: {name}")
    if check:
        print(f"snippet-index: {len(snippets)} snippets, {stale} stale blocks")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
