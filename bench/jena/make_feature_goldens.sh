#!/usr/bin/env bash
# Recomputes the golden closures of tests/data/jena/features/ with Apache Jena 4.5.0 (Debian's
# libapache-jena-java; GenericRuleReasoner in its default hybrid mode, bench/jena/JenaGolden.java):
# for each CASE.rules, the triples Jena infers from its data beyond the data, as CASE.jena.nt.
# Run from anywhere; Jena reads `@include <file:...>` against the working folder, so this runs
# in the cases' folder. Not run by CI (the goldens are committed).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cases=$here/../../tests/data/jena/features
work=${WORK:-/tmp/ontoplan-jena}
source "$here/jena_classpath.sh"
javac -nowarn -cp "$cp" -d "$work/classes" "$here/JenaGolden.java"
cd "$cases"
data_of() {  # the data file of a case: CASE.ttl, or family.ttl
  if [ -f "$1.ttl" ]; then echo "$1.ttl"; else echo family.ttl; fi
}
for rules in *.rules; do
  c=${rules%.rules}
  java -cp "$cp" JenaGolden "$rules" "$(data_of "$c")" "$c.jena.nt" 2> /dev/null
  echo "$c: $(wc -l < "$c.jena.nt") triples"
done
