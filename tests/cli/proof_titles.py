"""Every test title named in proofs/*.md exists in tests/.

Convention (proofs/README.md): in proofs/, straight double quotes "..." enclose test titles only
(prose quotations use “...”). A quoted title may abbreviate with … or ...: its fragments must occur,
in any test title, in that order. A title is a doctest TEST_CASE / TEST_CASE_TEMPLATE string in
tests/**/*.cpp|hpp or the name of a CLI test tests/cli/<name>.sh.

usage: proof_titles.py <repository root> [<proofs dir>]; prints the missing titles, exits 1 if
there are any.
"""
import glob
import os
import re
import sys


def test_titles(root):
    titles = []
    for path in glob.glob(os.path.join(root, "tests/**/*.[ch]pp"), recursive=True):
        text = open(path, encoding="utf-8").read()
        for m in re.finditer(r'TEST_CASE(?:_TEMPLATE)?\s*\(\s*((?:"(?:[^"\\]|\\.)*"\s*)+)', text):
            titles.append("".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1))))
    titles += [os.path.basename(p)[:-3] for p in glob.glob(os.path.join(root, "tests/cli/*.sh"))]
    return titles


def in_order(fragments, title):
    at = 0
    for f in fragments:
        at = title.find(f, at)
        if at < 0:
            return False
        at += len(f)
    return True


def main(root, proofs):
    titles = test_titles(root)
    named, missing = 0, []
    for path in sorted(glob.glob(os.path.join(proofs, "*.md"))):
        text = open(path, encoding="utf-8").read()
        for m in re.finditer(r'"([^"]*)"', text):
            quoted = re.sub(r"\s+", " ", m.group(1))
            fragments = [f.strip() for f in re.split(r"…|\.\.\.", quoted) if f.strip()]
            named += 1
            if not fragments or not any(in_order(fragments, t) for t in titles):
                line = text.count("\n", 0, m.start()) + 1
                missing.append(f'{os.path.basename(path)}:{line}: "{quoted}"')
    for m in missing:
        print("no such test:", m)
    print(f"{named} test titles named in proofs/, {len(missing)} missing; {len(titles)} tests")
    return 1 if missing or named == 0 or not titles else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else os.path.join(sys.argv[1], "proofs")))
