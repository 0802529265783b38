#!/usr/bin/env python3
"""Checks that every repository path the documentation names exists.

  check_doc_paths.py ROOT [DOC...]

DOCs default to README.md, docs/*.md and scenarios/README.md under ROOT.

What counts as a path (so that examples such as `rel/path.obj`, output files
such as `out/demo/report.json` and placeholders such as `DIR/<file stem>/` are
not taken for one):
- the target of a Markdown link or image, `[text](target)`, unless it is a URL
  or an anchor: resolved from the doc's folder, as a Markdown viewer does;
- a word of inline code (`...`) or of a fenced code block whose first segment
  (before the first '/') names an entry of the repository root (other than
  build/ and out/, which the build makes) or of the doc's own folder: resolved
  from there. Surrounding brackets, quotes and punctuation are stripped, and a
  trailing ":LINE" too. `*` and `?` are globs, `<name>` matches any one
  segment name, and `{a,b}` expands to both; a glob must match something.

Prints one line per missing path, "DOC:LINE: PATH does not exist", and exits
1 when there is any; exits 0 otherwise, 2 on bad arguments.
"""
import glob
import os
import re
import sys

SKIPPED_ROOT_ENTRIES = {".git", "build", "out"}
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
INLINE_CODE = re.compile(r"(`+)(.+?)\1")
LEADING = "([{\"'"
TRAILING = ")]}\"',;.:"


def expand_braces(text):
    """`a/{b,c}.x` -> [`a/b.x`, `a/c.x`] (innermost first, nested allowed)."""
    match = re.search(r"\{([^{}]*)\}", text)
    if not match:
        return [text]
    out = []
    for choice in match.group(1).split(","):
        out.extend(expand_braces(text[: match.start()] + choice + text[match.end():]))
    return out


def strip_word(word):
    while word and word[0] in LEADING and not (word[0] == "{" and "}" in word):
        word = word[1:]
    while word and word[-1] in TRAILING and not (word[-1] == "}" and "{" in word):
        word = word[:-1]
    return re.sub(r":\d+(-\d+)?$", "", word)


def exists(base, path):
    pattern = re.sub(r"<[^<>/]+>", "*", path)
    for candidate in expand_braces(pattern):
        full = os.path.join(base, candidate)
        if any(c in candidate for c in "*?"):
            if not glob.glob(full):
                return False
        elif not os.path.exists(full):
            return False
    return True


def code_word_paths(word, root_entries, doc_entries):
    """The folders a code word is a path from ([] when it is not a path)."""
    word = strip_word(word)
    if not word or "://" in word or word[0] in "/~$-" or "=" in word:
        return word, []
    first = word.split("/", 1)[0]
    bases = []
    if first in root_entries:
        bases.append("root")
    if first in doc_entries:
        bases.append("doc")
    return word, bases


def check_doc(root, doc):
    """Yields (line number, path) for each missing path named in doc."""
    doc_dir = os.path.dirname(os.path.join(root, doc))
    root_entries = set(os.listdir(root)) - SKIPPED_ROOT_ENTRIES
    doc_entries = set(os.listdir(doc_dir))
    in_fence = False
    with open(os.path.join(root, doc), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if line.lstrip().startswith("```"):
                in_fence = not in_fence
                continue
            words = []
            if in_fence:
                words = line.split()
            else:
                for target in LINK.findall(line):
                    if "://" in target or target.startswith(("#", "mailto:")):
                        continue
                    target = target.split("#", 1)[0]
                    if not os.path.exists(os.path.join(doc_dir, target)):
                        yield number, target
                for _, code in INLINE_CODE.findall(line):
                    words.extend(code.split())
            for word in words:
                path, bases = code_word_paths(word, root_entries, doc_entries)
                if not bases:
                    continue
                folders = {"root": root, "doc": doc_dir}
                if not any(exists(folders[b], path) for b in bases):
                    yield number, path


def main(argv):
    if len(argv) < 2 or not os.path.isdir(argv[1]):
        print("usage: check_doc_paths.py ROOT [DOC...]", file=sys.stderr)
        return 2
    root = argv[1]
    docs = argv[2:] or ["README.md", "scenarios/README.md"] + sorted(
        os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    missing = 0
    for doc in docs:
        if not os.path.isfile(os.path.join(root, doc)):
            print(f"{doc}: the doc itself does not exist")
            missing += 1
            continue
        for number, path in check_doc(root, doc):
            print(f"{doc}:{number}: {path} does not exist")
            missing += 1
    if missing:
        print(f"{missing} missing path{'s' if missing != 1 else ''}")
        return 1
    print(f"every path named in {len(docs)} docs exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
