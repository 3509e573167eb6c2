#!/usr/bin/env python3
"""Holds src/ and apps/ to the house limits: no file over 700 lines and no function over 120 lines, unless
the file or the function states its reason.

A function here is a definition that opens at column 0 (sinew's namespaces do not indent) and
ends at the next line that is a lone '}' at column 0. A reason is a comment line
'// sinew: long-file: WHY' anywhere in the file's first 20 lines, or
'// sinew: long-function: WHY' on one of the three lines above the definition.

Usage: check_sizes.py ROOT  (exit 1 and one line a breach when any limit is passed)
"""
import pathlib
import re
import sys

MAX_FILE = 700
MAX_FUNCTION = 120
SOURCES = ('.cpp', '.hpp', '.inc')
# A definition's first line: no leading space, not a preprocessor line, comment, label or brace.
START = re.compile(r'^(?![\s#/{}])(?!(namespace|struct|class|enum|union|template\s*<[^>]*>\s*(struct|class))\b).*\(')


def breaches(path, root):
    lines = path.read_text(encoding='utf-8').splitlines()
    rel = path.relative_to(root)
    if len(lines) > MAX_FILE and not any('sinew: long-file:' in l for l in lines[:20]):
        yield f'{rel}: {len(lines)} lines (over {MAX_FILE}; split it by stage, or state why at its top)'
    i = 0
    while i < len(lines):
        if START.match(lines[i]) and not lines[i].rstrip().endswith(';'):
            # The body opens on this line or within the signature's next few lines.
            j = i
            while j < len(lines) and j < i + 6 and '{' not in lines[j] and not lines[j].rstrip().endswith(';'):
                j += 1
            if j < len(lines) and '{' in lines[j] and not lines[j].rstrip().endswith('}'):
                end = j + 1
                while end < len(lines) and lines[end] != '}':
                    if lines[end].startswith('}  // namespace'):
                        break
                    end += 1
                length = end - i + 1
                reasoned = any('sinew: long-function:' in l for l in lines[max(0, i - 3):i])
                if length > MAX_FUNCTION and end < len(lines) and lines[end] == '}' and not reasoned:
                    yield (f'{rel}:{i + 1}: function of {length} lines (over {MAX_FUNCTION}; split it '
                           f'into named stages, or state why above it): {lines[i].strip()[:80]}')
                i = end
        i += 1


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else '.').resolve()
    files = [p for d in ('src', 'apps') for p in sorted((root / d).rglob('*')) if p.suffix in SOURCES]
    found = [b for p in files for b in breaches(p, root)]
    for b in found:
        print(b)
    print(f'check_sizes: {len(files)} files in src/ and apps/, {len(found)} over the limits')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
