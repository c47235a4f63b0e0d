#!/usr/bin/env python3
"""Inlines the @include lines of a rule file (relative to the including file), for Jena, which
resolves @include against the working directory. Usage: flatten_rules.py RULES > FLAT"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*@include\s+<([^>]+)>\s*\.\s*$')


def flatten(path, seen, out):
    path = os.path.abspath(path)
    if path in seen:
        return
    seen.add(path)
    with open(path, encoding='utf-8') as f:
        for line in f:
            m = INCLUDE.match(line)
            if m:
                flatten(os.path.join(os.path.dirname(path), m.group(1)), seen, out)
            else:
                out.append(line if line.endswith('\n') else line + '\n')


lines = []
flatten(sys.argv[1], set(), lines)
sys.stdout.write(''.join(lines))
