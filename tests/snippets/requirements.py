#!/usr/bin/env python3
"""Compile tests of what the snippets' headers promise (tests snippet_requirements,
snippet_option_order and snippet_default_wrap; label "unit": no GPU).

usage: requirements.py requirements|option-order|default-wrap --include DIR --out DIR
                       [--glslang PATH] [--glslc PATH] [--spirv-remap PATH]

Every shaders/include/texfilter/*.glsl is read with tools/snippet_header.py, so a new snippet that
follows the header template is tested without editing this file. For each snippet a shader is
generated that includes it and calls every `use:` signature (each optional [ ] level: every
overload the header lists), and compiled:

requirements
  - at the `requires: GLSL <N>` line's version, as a fragment shader for Vulkan (glslangValidator
    -V, vulkan1.0), OpenGL SPIR-V (-G) and plain OpenGL GLSL (-l), and as a compute shader; the
    -V and -G front ends refuse #version below 140 and 330, so those compile at max(N, floor);
  - one #version below N (plain GLSL, where the generated scaffolding alone compiles there): it
    must FAIL, so the header cannot claim more than the code needs;
  - GLSL ES: at the documented `N es` (and it must fail one step below), or, for "none", it must
    fail at 320 es;
  - the OpenGL recipe of docs/snippets.md: glslc -E, then the #line and include-extension lines
    removed, compiles as plain GLSL with no #include left;
  - every flag option of the file on, at N;
  - every `requires: <subjects>: ...` line: the entry points or options named compile with what
    it lists (version, fragment stage, Vulkan version, #extension) and fail without each part
    (one version lower, in a compute shader, at Vulkan 1.0, without the #extension line).
option-order
  - every option (a `TF_* = default` or `TF_* (flag)` line): defined before the #include it
    compiles; defined after it, the compile fails with a macro redefinition naming the option;
    and so it does after the #include of every other snippet that includes its file (directly
    or not: TF_LAVAPIPE_LOD after texfilter/ewa.glsl, which includes texfilter/lod.glsl).
default-wrap
  - every overload without a wrap argument (a `use:` line whose optional part starts with
    `int wrap`) follows TF_DEFAULT_WRAP: the same SPIR-V as the call with that wrap mode.
"""
import argparse
import concurrent.futures
import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import snippet_header as sh  # noqa: E402

LITERALS = {"float": "0.5", "int": "1", "uint": "1u", "bool": "true"}
TEXTURES = {"sampler2D": "req_texture", "usampler2D": "req_utexture"}  # the uniforms a call passes


def literal(type_):
    if type_ in LITERALS:
        return LITERALS[type_]
    if re.fullmatch(r"[biu]?vec[234]", type_):
        inner = {"b": "true", "i": "1", "u": "1u"}.get(type_[0], "0.5")
        return f"{type_}({inner})"
    raise ValueError(f"no literal for type {type_}")


def calls(uses):
    """(locals, statements) calling every use: line at every optional level."""
    decls, stmts, n = [], [], 0
    for u in uses:
        for t in u.generic_types():
            for depth in range(u.max_depth() + 1):
                args = []
                for p in (p for p in u.params if p.depth <= depth):
                    type_ = t if p.type == "T" else p.type
                    if type_ in TEXTURES:
                        args.append(TEXTURES[type_])
                    elif p.qualifier in ("out", "inout"):
                        decls.append(f"  {type_} req_out{n} = {literal(type_)};")
                        args.append(f"req_out{n}")
                        n += 1
                    else:
                        args.append(literal(type_))
                call = f"{u.name}({', '.join(args)})"
                stmts.append(f"  {call};" if u.ret == "void" else f"  req_sink += req_float({call});")
    return decls, stmts


SINK_TYPES = [("float", "x"), ("int", "float(x)"), ("bool", "x ? 1.0 : 0.0"), ("vec2", "x.x"), ("vec3", "x.x"),
              ("vec4", "x.x"), ("ivec2", "float(x.x)"), ("ivec3", "float(x.x)"), ("ivec4", "float(x.x)")]
UINT_SINK_TYPES = [("uint", "float(x)"), ("uvec2", "float(x.x)"), ("uvec3", "float(x.x)"), ("uvec4", "float(x.x)")]


def sink(number, es):
    """req_float(x) for every type a `use:` line may return; uint types where the #version has
    them (GLSL 130, GLSL ES 300), so a snippet's scaffolding one version below still compiles."""
    types = SINK_TYPES + (UINT_SINK_TYPES if (es and number >= 300) or (not es and number >= 130) else [])
    return "\n".join(f"float req_float({t} x) {{ return {e}; }}" for t, e in types)


def textures(number, es):
    """The texture uniforms of the scaffolding: usampler2D where the #version has it (GLSL 130,
    GLSL ES 300), so a snippet that needs it fails one version below for want of it."""
    has_uint = (es and number >= 300) or (not es and number >= 130)
    return "uniform sampler2D req_texture;" + ("\nuniform highp usampler2D req_utexture;" if has_uint else "")


def shader(version, stage, include=None, uses=(), defines=(), after=(), extensions=()):
    """A generated shader; version is 450 or '310 es'; include None gives the scaffolding only."""
    number = int(str(version).split()[0])
    es = str(version).endswith("es") or number == 100
    lines = [f"#version {version}", "#extension GL_GOOGLE_include_directive : require"]
    lines += [f"#extension {e} : require" for e in extensions]
    if es:
        lines += ["precision highp float;", "precision highp int;"]
    lines += [f"#define {d}" for d in defines]
    if include:
        lines.append(f'#include "texfilter/{include}"')
    lines += [f"#define {d}" for d in after]
    lines += [textures(number, es), sink(number, es)]
    legacy = (number < 130 and not es) or (es and number < 300)
    if stage == "comp":
        lines += ["layout(local_size_x = 1) in;", "buffer ReqOut { float value; } req_result;"]
        write = "  req_result.value = req_sink;"
    elif legacy:
        write = "  gl_FragColor = vec4(req_sink);"
    else:
        lines.append("out vec4 req_color;")
        write = "  req_color = vec4(req_sink);"
    decls, stmts = calls(uses) if include else ([], [])
    lines += ["void main() {", "  float req_sink = 0.0;"] + decls + stmts + [write, "}", ""]
    return "\n".join(lines)


class Runner:
    def __init__(self, args):
        self.args = args
        self.failures = []
        self.count = 0
        self.jobs = []
        self.pool = concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2)

    def compile(self, name, source, stage, target, vulkan="1.0"):
        """Submits a compile; returns a future of (ok, output). target: vulkan, opengl, gl,
        glslang-e or glslc-e."""
        path = os.path.join(self.args.out, f"{name}.{stage}")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(source)
        inc = f"-I{self.args.include}"
        if target == "vulkan":
            cmds = [[self.args.glslang, "-V", "--target-env", f"vulkan{vulkan}", "--amb", "--aml", inc,
                     "-o", os.devnull, path]]
        elif target == "opengl":
            cmds = [[self.args.glslang, "-G", "--target-env", "opengl", "--amb", "--aml", inc, "-o", os.devnull, path]]
        elif target == "gl":
            cmds = [[self.args.glslang, "-l", inc, path]]
        elif target == "glslang-e":  # the OpenGL recipes: expand the includes, strip #line and
            cmds = [[self.args.glslang, "-E", inc, path]]  # the include extension: plain GLSL
        else:
            cmds = [[self.args.glslc, "-E", "-I", self.args.include, path]]
        def run():
            out = ""
            for cmd in cmds:
                p = subprocess.run(cmd, capture_output=True, text=True)
                out += p.stdout + p.stderr
                if p.returncode != 0:
                    return False, out
            if target in ("glslang-e", "glslc-e"):
                text = "\n".join(l for l in p.stdout.split("\n")
                                 if not l.startswith("#line") and "GL_GOOGLE_include_directive" not in l)
                if "#include" in text:
                    return False, out + "\n#include left after glslc -E"
                expanded = os.path.join(self.args.out, f"{name}.expanded.{stage}")
                with open(expanded, "w", encoding="utf-8") as fh:
                    fh.write(text)
                p = subprocess.run([self.args.glslang, "-l", expanded], capture_output=True, text=True)
                return p.returncode == 0, out + p.stdout + p.stderr
            return True, out
        return self.pool.submit(run)

    def expect(self, what, ok_expected, name, source, stage, target, vulkan="1.0", output_must=()):
        self.count += 1
        self.jobs.append((what, ok_expected, name, stage, output_must, self.compile(name, source, stage, target, vulkan)))

    def finish(self):
        for what, ok_expected, name, stage, output_must, future in self.jobs:
            ok, out = future.result()
            missing = [m for m in output_must if m not in out]
            if ok != ok_expected or (not ok and missing):
                expected = "compile" if ok_expected else "fail" + (f" naming {', '.join(missing)}" if missing else "")
                self.failures.append(f"{what}: expected to {expected} ({self.args.out}/{name}.{stage}):\n"
                                     + "\n".join("    " + l for l in out.strip().split("\n")[:8]))
        self.pool.shutdown()
        for f in self.failures:
            print("FAIL " + f)
        print(f"{self.count} compiles, {len(self.failures)} not as the headers say")
        return 1 if self.failures else 0


def below(version, versions):
    i = versions.index(version)
    return versions[i - 1] if i > 0 else None


def special_subjects(s):
    return {subject for r in s.requirements for subject in r.subjects}


def requirements(s, run, snippets):
    base = s.base
    plain_uses = [u for u in s.uses if u.name not in special_subjects(s)]
    stem = s.file[:-5]
    v = base.glsl
    for target, floor in (("vulkan", 140), ("opengl", 330), ("gl", 110)):
        run.expect(f"{s.file}: GLSL {v} fragment ({target})", True, f"{stem}_{target}",
                   shader(max(v, floor), "frag", s.file, plain_uses), "frag", target)
    run.expect(f"{s.file}: GLSL {v} compute (vulkan)", True, f"{stem}_compute",
               shader(max(v, 430), "comp", s.file, plain_uses), "comp", "vulkan")
    run.expect(f"{s.file}: the glslangValidator -E recipe for OpenGL", True, f"{stem}_expanded",
               shader(v, "frag", s.file, plain_uses), "frag", "glslang-e")
    run.expect(f"{s.file}: the glslc -E recipe for OpenGL (#version 140 or later)", True,
               f"{stem}_expanded_glslc", shader(max(v, 140), "frag", s.file, plain_uses), "frag", "glslc-e")
    lower = below(v, sh.GLSL_VERSIONS)
    if lower:
        run.expect(f"scaffolding at GLSL {lower}", True, f"{stem}_scaffold_{lower}",
                   shader(lower, "frag"), "frag", "gl")
        run.expect(f"{s.file}: GLSL {lower}, below the documented {v}", False, f"{stem}_below",
                   shader(lower, "frag", s.file, plain_uses), "frag", "gl")
    if base.es == "none":
        run.expect(f"{s.file}: GLSL ES 320 (documented: none)", False, f"{stem}_es",
                   shader("320 es", "frag", s.file, plain_uses), "frag", "gl")
    else:
        es = int(base.es)
        run.expect(f"{s.file}: GLSL ES {es}", True, f"{stem}_es",
                   shader(f"{es} es", "frag", s.file, plain_uses), "frag", "gl")
        lower_es = below(es, sh.ES_VERSIONS)
        if lower_es:
            version = f"{lower_es} es" if lower_es > 100 else "100"
            run.expect(f"scaffolding at GLSL ES {lower_es}", True, f"{stem}_scaffold_es{lower_es}",
                       shader(version, "frag"), "frag", "gl")
            run.expect(f"{s.file}: GLSL ES {lower_es}, below the documented {es}", False, f"{stem}_es_below",
                       shader(version, "frag", s.file, plain_uses), "frag", "gl")
    flags = [o.name for o in s.options if o.flag and o.name not in special_subjects(s)]
    if flags:
        run.expect(f"{s.file}: GLSL {v} with {', '.join(flags)}", True, f"{stem}_flags",
                   shader(max(v, 140), "frag", s.file, plain_uses, defines=flags), "frag", "vulkan")
    for subject in sorted(special_subjects(s)):
        subject_requirements(s, subject, run)


def subject_requirements(s, subject, run):
    r = s.requirement_of(subject)
    is_option = subject.startswith("TF_")
    uses = [u for u in s.uses if u.name not in special_subjects(s)] if is_option else \
           [u for u in s.uses if u.name == subject]
    defines = [subject] if is_option else []
    v = max(s.base.glsl, r.glsl or 0, 140)
    vulkan = r.vulkan or "1.0"
    stage = "frag" if r.fragment else "comp"
    version = max(v, 430) if stage == "comp" else v
    name = f"{s.file[:-5]}_{subject}"
    def make(version=version, stage=stage, extensions=r.extensions):
        return shader(version, stage, s.file, uses, defines=defines, extensions=extensions)
    run.expect(f"{s.file}: {subject} with what it requires", True, name, make(), stage, "vulkan", vulkan)
    if r.glsl and not r.vulkan and below(r.glsl, sh.GLSL_VERSIONS) >= max(s.base.glsl, 110):
        lower = below(r.glsl, sh.GLSL_VERSIONS)
        run.expect(f"{s.file}: {subject} at GLSL {lower}, below {r.glsl}", False, name + "_below",
                   make(version=lower), stage, "gl")
    if r.fragment:
        run.expect(f"{s.file}: {subject} in a compute shader (fragment stage only)", False, name + "_compute",
                   make(version=max(v, 430), stage="comp"), "comp", "vulkan", vulkan)
    if r.vulkan:
        run.expect(f"{s.file}: {subject} at Vulkan 1.0 (needs {r.vulkan})", False, name + "_vulkan10",
                   make(), stage, "vulkan", "1.0")
    if r.extensions:
        run.expect(f"{s.file}: {subject} without #extension {', '.join(r.extensions)}", False, name + "_noext",
                   make(extensions=[]), stage, "vulkan", vulkan, output_must=r.extensions[:1])
    if r.es == "none":
        run.expect(f"{s.file}: {subject} at GLSL ES 320 (documented: none)", False, name + "_es",
                   shader("320 es", "frag", s.file, uses, defines=defines, extensions=r.extensions), "frag", "gl")


def included_files(s, by_file):
    """The snippets s includes, directly or through another snippet (file names)."""
    with open(s.path, encoding="utf-8") as fh:
        direct = re.findall(r'^#include "texfilter/([A-Za-z0-9_]+\.glsl)"', fh.read(), re.M)
    found = set()
    for f in direct:
        if f in by_file and f not in found:
            found |= {f} | included_files(by_file[f], by_file)
    return found


def option_order(s, run, snippets):
    by_file = {x.file: x for x in snippets}
    includers = [x for x in snippets if s.file in included_files(x, by_file)]
    for o in s.options:
        value = "" if o.flag else f"({o.default})"
        r = s.requirement_of(o.name)
        extensions = r.extensions if r else []
        vulkan = (r.vulkan if r else None) or "1.0"
        uses = [u for u in s.uses if u.name not in special_subjects(s)]
        v = max(s.base.glsl, 140)
        name = f"{s.file[:-5]}_{o.name}"
        define = f"{o.name} {value}".strip()
        run.expect(f"{s.file}: {o.name} defined before the #include", True, name + "_before",
                   shader(v, "frag", s.file, uses, defines=[define], extensions=extensions), "frag", "vulkan", vulkan)
        run.expect(f"{s.file}: {o.name} defined after the #include", False, name + "_after",
                   shader(v, "frag", s.file, uses, after=[define], extensions=extensions), "frag", "vulkan", vulkan,
                   output_must=["Macro redefined", o.name])
        for x in includers:  # the option's file came in through x: too late as well
            x_uses = [u for u in x.uses if u.name not in special_subjects(x)]
            run.expect(f"{o.name} defined after texfilter/{x.file} (which includes {s.file})", False,
                       f"{name}_after_{x.file[:-5]}",
                       shader(max(v, x.base.glsl), "frag", x.file, x_uses, after=[define], extensions=extensions),
                       "frag", "vulkan", vulkan, output_must=["Macro redefined", o.name])


def varying_literal(type_):
    """A value the optimizer cannot fold: from gl_FragCoord."""
    return {"float": "gl_FragCoord.x", "int": "int(gl_FragCoord.x)", "vec2": "gl_FragCoord.xy * 0.01",
            "ivec2": "ivec2(gl_FragCoord.xy)", "vec3": "gl_FragCoord.xyz",
            "vec4": "gl_FragCoord"}.get(type_) or literal(type_)


def default_wrap(s, run, snippets):
    """Every overload without a wrap argument (a `use:` line whose optional level starts with
    `int wrap`) uses TF_DEFAULT_WRAP: with TF_DEFAULT_WRAP defined to TF_WRAP_MIRROR, the short
    call compiles (glslc -O, ids canonicalized by spirv-remap) to the same SPIR-V as the call
    with TF_WRAP_MIRROR, and without the define to a different one (so the comparison can fail)."""
    for u in s.uses:
        wrap = next((p for p in u.params if p.name == "wrap" and p.type == "int" and p.depth > 0), None)
        if wrap is None:
            continue
        short = [p for p in u.params if p.depth < wrap.depth]
        args = [TEXTURES.get(p.type) or varying_literal(p.type) for p in short]
        calls = {"short": f"{u.name}({', '.join(args)})",
                 "explicit": f"{u.name}({', '.join(args + ['TF_WRAP_MIRROR'])})"}
        variants = {"default": (["TF_DEFAULT_WRAP TF_WRAP_MIRROR"], "short"), "explicit": ([], "explicit"),
                    "repeat": ([], "short")}
        folder = os.path.join(run.args.out, f"{u.name}_wrap")
        os.makedirs(folder, exist_ok=True)
        futures = {}
        for name, (defines, call) in variants.items():
            lines = [f"#version {max(s.base.glsl, 140)}", "#extension GL_GOOGLE_include_directive : require"]
            lines += [f"#define {d}" for d in defines]
            lines += [f'#include "texfilter/{s.file}"', textures(140, False), sink(140, False),
                      "out vec4 req_color;", f"void main() {{ req_color = vec4(req_float({calls[call]})); }}", ""]
            path = os.path.join(folder, f"{name}.frag")
            with open(path, "w", encoding="utf-8") as fh:
                fh.write("\n".join(lines))
            cmd = [run.args.glslc, "-O", "--target-env=vulkan1.0", "-fauto-map-locations", "-fauto-bind-uniforms",
                   "-I", run.args.include, "-o", path + ".spv", path]
            futures[name] = run.pool.submit(subprocess.run, cmd, capture_output=True, text=True)
        run.count += len(variants)
        results = {name: f.result() for name, f in futures.items()}
        bad = [f"{n}: {r.stdout}{r.stderr}" for n, r in results.items() if r.returncode != 0]
        if bad:
            run.failures.append(f"{s.file}: {u.name} does not compile:\n" + "\n".join(bad))
            continue
        remapped = os.path.join(folder, "remapped")
        os.makedirs(remapped, exist_ok=True)
        subprocess.run([run.args.spirv_remap, "--map", "all", "--strip", "all", "--dce", "all", "-i"]
                       + [os.path.join(folder, f"{n}.frag.spv") for n in variants] + ["-o", remapped],
                       capture_output=True, check=True)
        spirv = {}
        for n in variants:
            with open(os.path.join(remapped, f"{n}.frag.spv"), "rb") as fh:
                spirv[n] = fh.read()
        if spirv["default"] != spirv["explicit"]:
            run.failures.append(f"{s.file}: {u.name} without a wrap argument ignores TF_DEFAULT_WRAP ({folder})")
        elif spirv["repeat"] == spirv["explicit"]:
            run.failures.append(f"{s.file}: {u.name}: TF_WRAP_REPEAT and TF_WRAP_MIRROR give the same SPIR-V, "
                                f"so the comparison proves nothing ({folder})")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mode", choices=["requirements", "option-order", "default-wrap"])
    parser.add_argument("--include", required=True, help="the folder holding texfilter/*.glsl")
    parser.add_argument("--out", required=True)
    parser.add_argument("--glslang", default="glslangValidator")
    parser.add_argument("--glslc", default="glslc")
    parser.add_argument("--spirv-remap", default="spirv-remap")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    snippets = sh.all_snippets(os.path.join(args.include, "texfilter"))
    errors = [e for s in snippets for e in s.errors]
    if errors:
        print("headers that do not follow the template (docs/snippets.md, 'Writing a snippet'):")
        print("\n".join("  " + e for e in errors))
        return 1
    run = Runner(args)
    check = {"requirements": requirements, "option-order": option_order, "default-wrap": default_wrap}[args.mode]
    for s in snippets:
        check(s, run, snippets)
    print(f"{len(snippets)} snippets: {', '.join(s.file for s in snippets)}")
    return run.finish()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
