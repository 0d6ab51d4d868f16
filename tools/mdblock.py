#!/usr/bin/env python3
"""Replace a generated block of a Markdown file, between `<!-- NAME:begin -->` and `<!-- NAME:end -->`.

usage: some-command | tools/mdblock.py FILE NAME

The file is written to a temporary name and renamed, so a failure leaves it as it was.
Used by tools/results-table.py and tools/make-docs.sh; standard library only.
"""
import os
import sys
import tempfile


def replace_block(path, name, block):
    begin_marker, end_marker = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    begin = text.find(begin_marker)
    end = text.find(end_marker, begin + len(begin_marker)) if begin >= 0 else -1
    if begin < 0 or end < 0:
        raise ValueError(f"{path}: markers {begin_marker} ... {end_marker} not found")
    new = text[: begin + len(begin_marker)] + "\n" + block + text[end:]
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(new)
        os.chmod(tmp, os.stat(path).st_mode & 0o777)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    block = sys.stdin.read()
    if not block.endswith("\n"):
        block += "\n"
    try:
        replace_block(argv[0], argv[1], block)
    except (OSError, ValueError) as e:
        print(f"mdblock: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
