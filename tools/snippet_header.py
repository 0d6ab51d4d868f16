"""Reads the header of a texfilter snippet (shaders/include/texfilter/*.glsl).

Every snippet starts with the same comment block (the template, docs/snippets.md "Writing a
snippet"); this module parses it into plain data, and lists where a header breaks the template.
Used by tools/snippet-index.py (the generated tables) and tests/snippets/requirements.py (the
compile tests of the `requires:` lines). Standard library only.

    // texfilter/<file>: <summary>
    // SPDX-License-Identifier: MIT
    // Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
    //
    // <what it is for>
    //
    // use: <type> <name>(<type> <param>, ... [, <optional params>])   // <note>
    //            <continuation of a long use: line, indented by 5 spaces or more>
    //
    // options (#define before the first texfilter #include):
    //   TF_<NAME> = <default>   <what it does>
    //   TF_<FLAG> (flag)        <what it does>
    //
    // formula: ...
    //
    // requires: GLSL <N>, GLSL ES <N>|none (<why>)
    // requires: <entry points or options>: <items> (<why>)
    //
    // cite: ...
"""
import dataclasses
import os
import re

SNIPPET_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "shaders", "include", "texfilter")
SPDX = "// SPDX-License-Identifier: MIT"
# The licence line names the file with the full text (LICENSE at the root, installed as
# share/doc/texfilter/LICENSE by the snippets component), so a copied snippet says where it is.
COPYRIGHT = "// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file."

# GLSL #version steps, oldest first (desktop and ES).
GLSL_VERSIONS = [110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460]
ES_VERSIONS = [100, 300, 310, 320]


@dataclasses.dataclass
class Param:
    qualifier: str  # "", "in", "out" or "inout"
    type: str
    name: str
    depth: int      # 0: required; n: inside n levels of [ ] (optional, an overload)


@dataclasses.dataclass
class Use:
    ret: str
    name: str
    params: list
    note: str
    line: int

    def max_depth(self):
        return max((p.depth for p in self.params), default=0)

    def generic_types(self):
        """The instantiations of a generic type T (from a note "T: float, vec2"), else [None]."""
        if not any(p.type == "T" for p in self.params) and self.ret != "T":
            return [None]
        m = re.search(r"\bT:\s*([A-Za-z0-9_, ]+)", self.note)
        return [t.strip() for t in m.group(1).split(",") if t.strip()] if m else []

    def short(self):
        """The signature without types: tf_nearest(t, uv, level [, wrap])."""
        text, depth = "", 0
        for i, p in enumerate(self.params):
            text += " [" * (p.depth - depth)
            depth = p.depth
            text += (", " if i else "") + p.name
        return f"{self.name}({text}{']' * depth})"


@dataclasses.dataclass
class Option:
    name: str
    default: str  # None for a flag
    text: str
    line: int

    @property
    def flag(self):
        return self.default is None


@dataclasses.dataclass
class Requirement:
    subjects: list          # entry point / option names; empty: the whole file
    glsl: int = None        # minimum desktop #version
    es: str = None          # minimum ES #version ("300") or "none"
    fragment: bool = False  # fragment stage only
    vulkan: str = None      # minimum Vulkan version ("1.1")
    extensions: list = dataclasses.field(default_factory=list)
    why: str = ""
    line: int = 0


@dataclasses.dataclass
class Snippet:
    path: str
    file: str               # "ewa.glsl"
    summary: str = ""
    uses: list = dataclasses.field(default_factory=list)
    options: list = dataclasses.field(default_factory=list)
    requirements: list = dataclasses.field(default_factory=list)
    fields: set = dataclasses.field(default_factory=set)  # formula, cite, options seen
    errors: list = dataclasses.field(default_factory=list)

    @property
    def base(self):
        """The requirement of the whole file (no subjects)."""
        return next((r for r in self.requirements if not r.subjects), None)

    def entry_names(self):
        names = []
        for u in self.uses:
            if u.name not in names:
                names.append(u.name)
        return names

    def requirement_of(self, subject):
        """All requirement lines naming subject, merged (None if there are none)."""
        lines = [r for r in self.requirements if subject in r.subjects]
        if not lines:
            return None
        merged = Requirement([subject])
        for r in lines:
            merged.glsl = max(merged.glsl or 0, r.glsl or 0) or None
            merged.es = r.es or merged.es
            merged.fragment = merged.fragment or r.fragment
            merged.vulkan = r.vulkan or merged.vulkan
            merged.extensions += [e for e in r.extensions if e not in merged.extensions]
        return merged

    def error(self, line, message):
        self.errors.append(f"{self.file}:{line}: {message}")


def _parse_params(text, snippet, line):
    params, depth, current, current_depth = [], 0, "", None
    def finish():
        nonlocal current, current_depth
        piece = current.strip()
        if piece:
            m = re.fullmatch(r"(?:(in|out|inout)\s+)?([A-Za-z_][A-Za-z0-9_]*)\s+([A-Za-z_][A-Za-z0-9_]*)", piece)
            if not m:
                snippet.error(line, f"use: parameter '{piece}' is not '[out] <type> <name>'")
            else:
                params.append(Param(m.group(1) or "", m.group(2), m.group(3), current_depth))
        current, current_depth = "", None
    for ch in text:
        if ch in "[],":
            finish()
            depth += {"[": 1, "]": -1, ",": 0}[ch]
            continue
        if current_depth is None and not ch.isspace():
            current_depth = depth
        current += ch
    finish()
    if depth != 0:
        snippet.error(line, "use: unbalanced [ ]")
    return params


def _parse_use(text, snippet, line):
    body, _, note = text.partition("//")
    m = re.fullmatch(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s+(tf_[A-Za-z0-9_]*)\s*\((.*)\)\s*", body)
    if not m:
        snippet.error(line, f"use: '{body.strip()}' is not '<type> tf_<name>(<params>)'")
        return
    snippet.uses.append(Use(m.group(1), m.group(2), _parse_params(m.group(3), snippet, line), note.strip(), line))


def _parse_requirement(text, snippet, line):
    subjects = []
    m = re.match(r"\s*((?:(?:tf_|TF_)[A-Za-z0-9_]*\s*,\s*)*(?:tf_|TF_)[A-Za-z0-9_]*)\s*:\s*(.*)$", text)
    if m:
        subjects = [s.strip() for s in m.group(1).split(",")]
        text = m.group(2)
    why = " ".join(re.findall(r"\(([^)]*)\)", text))
    items = [i.strip() for i in re.sub(r"\([^)]*\)", "", text).split(",") if i.strip()]
    r = Requirement(subjects, why=why, line=line)
    for item in items:
        if m := re.fullmatch(r"GLSL (\d+)", item):
            r.glsl = int(m.group(1))
            if r.glsl not in GLSL_VERSIONS:
                snippet.error(line, f"requires: GLSL {r.glsl} is not a GLSL version")
        elif m := re.fullmatch(r"GLSL ES (\d+|none)", item):
            r.es = m.group(1)
            if r.es != "none" and int(r.es) not in ES_VERSIONS:
                snippet.error(line, f"requires: GLSL ES {r.es} is not a GLSL ES version")
        elif item == "fragment stage":
            r.fragment = True
        elif m := re.fullmatch(r"Vulkan (1\.[0-9])", item):
            r.vulkan = m.group(1)
        elif m := re.fullmatch(r"#extension ([A-Za-z0-9_]+)", item):
            r.extensions.append(m.group(1))
        else:
            snippet.error(line, f"requires: unknown item '{item}' (GLSL N, GLSL ES N|none, fragment "
                                "stage, Vulkan 1.N, #extension NAME)")
    snippet.requirements.append(r)


def _header_lines(text):
    lines = []
    for line in text.split("\n"):
        if not line.startswith("//"):
            break
        lines.append(line)
    return lines


def parse(path):
    """Parses the header of the snippet at path; problems are in .errors (empty if it follows
    the template)."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    s = Snippet(path, os.path.basename(path))
    lines = _header_lines(text)
    if not lines or not (m := re.fullmatch(rf"// texfilter/{re.escape(s.file)}: (.+)", lines[0])):
        s.error(1, f"the first line must be '// texfilter/{s.file}: <summary>'")
    else:
        s.summary = m.group(1).rstrip(".")
    if len(lines) < 2 or lines[1] != SPDX:
        s.error(2, f"the second line must be '{SPDX}'")
    if len(lines) < 3 or lines[2] != COPYRIGHT:
        s.error(3, f"the third line must be '{COPYRIGHT}'")

    # Join continuation lines (// followed by 5 or more spaces) onto the entry above them.
    entries = []  # (line number, text)
    for i, line in enumerate(lines, start=1):
        if re.match(r"//\s{5,}\S", line) and entries and re.match(r"// (use|requires):|//   TF_", entries[-1][1]):
            entries[-1] = (entries[-1][0], entries[-1][1] + " " + line[2:].strip())
        else:
            entries.append((i, line))

    in_options = False
    for number, line in entries:
        if m := re.match(r"// use: (.*)$", line):
            _parse_use(m.group(1), s, number)
        elif m := re.match(r"// requires: (.*)$", line):
            _parse_requirement(m.group(1), s, number)
        elif re.match(r"// options \(#define before the first texfilter #include\):$", line):
            in_options = True
            s.fields.add("options")
            continue
        elif m := re.match(r"// (formula|cite): ", line):
            s.fields.add(m.group(1))
        elif in_options and (m := re.match(r"//   (TF_[A-Z0-9_]+) (?:= (\S+)|\(flag\))\s+(\S.*)$", line)):
            s.options.append(Option(m.group(1), m.group(2), m.group(3), number))
            continue
        elif in_options and re.match(r"//   \S", line):
            continue  # a note inside the options block
        elif re.match(r"// (options|use|requires|formula|cite)\b", line):
            s.error(number, f"'{line[3:40]}...' does not follow the template")
        in_options = False

    if not s.uses:
        s.error(1, "no `use:` line")
    for field in ("formula", "cite"):
        if field not in s.fields:
            s.error(1, f"no `{field}:` line")
    base = [r for r in s.requirements if not r.subjects]
    if len(base) != 1 or base[0].glsl is None or base[0].es is None:
        s.error(1, "needs one `requires: GLSL <N>, GLSL ES <N>|none (<why>)` line for the whole file")
    names = set(s.entry_names()) | {o.name for o in s.options}
    for r in s.requirements:
        for subject in r.subjects:
            if subject not in names:
                s.error(r.line, f"requires: {subject} is neither a `use:` entry point nor an option of this file")
    for u in s.uses:
        if not u.generic_types():
            s.error(u.line, f"use: {u.name} has a type T but no note 'T: <types>'")
    _check_options_against_code(s, text)
    return s


def _check_options_against_code(s, text):
    """Every option documented is the one the code defines, with the same default; every option
    the code defines is documented."""
    code = text[text.find("\n#") :]
    defaults = dict(re.findall(r"#ifndef (TF_[A-Z0-9_]+)\n#define \1 (.+)\n#endif", code))
    flags = set(re.findall(r"#ifdef (TF_[A-Z0-9_]+)\n#undef \1\n#define \1 1\n#else\n#define \1 0\n#endif", code))
    documented = {o.name: o for o in s.options}
    for name, value in defaults.items():
        if name.endswith("_GLSL"):
            continue
        o = documented.get(name)
        if o is None:
            s.error(1, f"option {name} (default {value}) is not in the header's options")
        elif o.default != value.strip():
            s.error(o.line, f"option {name}: the header says {o.default}, the code {value.strip()}")
    for name in flags:
        o = documented.get(name)
        if o is None or not o.flag:
            s.error(1, f"flag {name} is not in the header's options as '(flag)'")
    for o in s.options:
        if o.name not in defaults and o.name not in flags:
            s.error(o.line, f"option {o.name} is documented but not defined by this file "
                            "(#ifndef/#define default, or the flag pattern #ifdef/#undef/#define 1/#else/#define 0)")


def all_snippets(folder=SNIPPET_DIR):
    """Every snippet of folder, sorted by file name."""
    files = sorted(f for f in os.listdir(folder) if f.endswith(".glsl"))
    return [parse(os.path.join(folder, f)) for f in files]
