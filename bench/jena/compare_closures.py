#!/usr/bin/env python3
"""Compares two N-Triples closures as graphs up to what engines may legitimately write
differently: blank-node labels (Skolem nodes are named by each engine's own hash) and the
lexical form of numbers ("2.0E0" and "2.0" are the same double). Prints the verdict and, when
the closures differ, a sample of the triples only one side has.
Usage: compare_closures.py OURS.nt THEIRS.nt"""
import collections
import re
import sys

TERM = re.compile(r'\s*(<[^>]*>|_:\S+|"(?:[^"\\]|\\.)*"(?:\^\^<[^>]*>|@[A-Za-z0-9-]+)?)')
NUMERIC = ('integer', 'decimal', 'double', 'float', 'int', 'long', 'short', 'byte',
           'nonNegativeInteger', 'positiveInteger', 'negativeInteger', 'nonPositiveInteger',
           'unsignedInt', 'unsignedLong')


def canonical(term):
    if term.startswith('_:'):
        return '_:'
    m = re.match(r'"(.*)"\^\^<http://www.w3.org/2001/XMLSchema#(\w+)>$', term)
    if m and m.group(2) in NUMERIC:
        try:
            return 'num:%.9g' % float(m.group(1))
        except ValueError:
            return term
    if term.endswith('^^<http://www.w3.org/2001/XMLSchema#string>'):
        return term[:term.rindex('^^')]
    return term


def load(path):
    triples = collections.Counter()
    with open(path, encoding='utf-8') as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            terms, pos = [], 0
            for _ in range(3):
                m = TERM.match(line, pos)
                if not m:
                    raise SystemExit('%s: cannot read: %s' % (path, line[:120]))
                terms.append(canonical(m.group(1)))
                pos = m.end()
            triples[tuple(terms)] += 1
    return triples


ours, theirs = load(sys.argv[1]), load(sys.argv[2])
if ours == theirs:
    print('closures equal (%d triples)' % sum(ours.values()))
    sys.exit(0)
only_ours, only_theirs = ours - theirs, theirs - ours
print('closures DIFFER: %d triples only in ours, %d only in theirs'
      % (sum(only_ours.values()), sum(only_theirs.values())))
for name, diff in (('ours', only_ours), ('theirs', only_theirs)):
    for t in list(diff)[:5]:
        print('  only %s: %s' % (name, ' '.join(t)))
sys.exit(1)
