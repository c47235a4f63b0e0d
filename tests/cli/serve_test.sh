#!/usr/bin/env bash
# `ontoplan serve` with real clients: curl for the SPARQL Protocol and the Graph Store Protocol,
# rdflib's SPARQLStore for a client library (skipped when python3-rdflib is missing); servers on
# free loopback ports, stopped with SIGTERM.
set -uo pipefail
ontoplan=$1
source "$(dirname "$0")/check.sh"
command -v curl > /dev/null || { echo "SKIP: no curl"; exit 0; }

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done; rm -rf "$tmp"; }
trap cleanup EXIT

start() {  # name, options...: starts a server, sets $url and $pid
  local name=$1
  shift
  "$ontoplan" serve --port 0 "$@" > "$tmp/$name.out" 2> "$tmp/$name.err" &
  pid=$!
  pids+=("$pid")
  for _ in $(seq 100); do
    url=$(sed -n 's/^listening on //p' "$tmp/$name.out")
    [ -n "$url" ] && return
    sleep 0.05
  done
  echo "FAIL: $name did not start"; cat "$tmp/$name.err"; exit 1
}

printf '@prefix ex: <http://ex.org/> .\nex:a ex:radius 0.5 .\nex:b ex:radius 2 .\n' > "$tmp/d.ttl"
"$ontoplan" load --db "$tmp/s.db" "$tmp/d.ttl" > /dev/null
start rw --db "$tmp/s.db" --allow-update --token secret
rw=$url
rwPid=$pid
case "$url" in http://127.0.0.1:*/sparql) ok=yes ;; *) ok=no ;; esac
check "listens on loopback by default" yes "$ok"

q='PREFIX ex: <http://ex.org/> SELECT ?x WHERE { ?x ex:radius ?r FILTER(?r < 1) }'
out=$(curl -s -G "$url" --data-urlencode "query=$q")
check "GET query answers JSON" 1 "$(printf '%s\n' "$out" | grep -c '"value": "http://ex.org/a"')"
out=$(curl -s "$url" -H 'Content-Type: application/sparql-query' -H 'Accept: text/csv' --data-binary "$q")
check "POST query answers CSV" "$(printf 'x\r\nhttp://ex.org/a\r')" "$out"
code=$(curl -s -o "$tmp/bad" -w '%{http_code}' -G "$url" --data-urlencode 'query=SELECT ?x WHERE { ?x }')
check "a bad query is 400 with its position" "400 query:1:22" "$code $(cut -d: -f1-3 "$tmp/bad" | head -1 | cut -d' ' -f1)"

u='PREFIX ex: <http://ex.org/> INSERT DATA { ex:c ex:radius 0.2 }'
code=$(curl -s -o /dev/null -w '%{http_code}' "$url" -H 'Content-Type: application/sparql-update' --data-binary "$u")
check "an update without the token is 401" 401 "$code"
code=$(curl -s -o /dev/null -w '%{http_code}' "$url" -H 'Content-Type: application/sparql-update' \
  -H 'Authorization: Bearer secret' --data-binary "$u")
check "an update with the token is 200" 200 "$code"
out=$(curl -s -G "$url" --data-urlencode "query=$q" -H 'Accept: text/tab-separated-values' | sort)
check "the update is seen by the next query" "$(printf '<http://ex.org/a>\n<http://ex.org/c>\n?x')" "$out"
check "the update is in the database" 3 "$("$ontoplan" export --db "$tmp/s.db" | wc -l)"

out=$(curl -s "${url%/sparql}/data?default" | wc -l)
check "Graph Store GET reads the default graph" 3 "$out"
printf '@prefix ex: <http://ex.org/> . ex:z ex:radius 1 .\n' > "$tmp/put.ttl"
code=$(curl -s -o /dev/null -w '%{http_code}' -X PUT "${url%/sparql}/data?default" \
  -H 'Authorization: Bearer secret' -H 'Content-Type: text/turtle' --data-binary "@$tmp/put.ttl")
check "Graph Store PUT replaces it" "200 1" "$code $(curl -s "${url%/sparql}/data?default" | wc -l)"
code=$(curl -s -o /dev/null -w '%{http_code}' "${url%/sparql}/data?graph=http://g/")
check "a named graph is 400" 400 "$code"

start ro --db "$tmp/s.db" --max-request-mb 1
code=$(curl -s -o /dev/null -w '%{http_code}' "$url" -H 'Content-Type: application/sparql-update' --data-binary "$u")
check "updates are refused without --allow-update" 403 "$code"
head -c 2000000 /dev/zero | tr '\0' ' ' > "$tmp/big"
code=$(curl -s -o /dev/null -w '%{http_code}' "$url" -H 'Content-Type: application/sparql-query' --data-binary "@$tmp/big")
check "a request past --max-request-mb is 413" 413 "$code"

for i in $(seq 2000); do echo "<http://ex.org/n$i> <http://ex.org/p> \"$i\" ."; done > "$tmp/big.nt"
"$ontoplan" load --db "$tmp/big.db" "$tmp/big.nt" > /dev/null
start slow --db "$tmp/big.db" --timeout 0.3
code=$(curl -s -o "$tmp/slow" -w '%{http_code}' -G "$url" \
  --data-urlencode 'query=SELECT (COUNT(*) AS ?n) WHERE { ?a ?p ?b . ?c ?q ?d . ?e ?r ?f }')
check "a query past --timeout is 503" 503 "$code"
code=$(curl -s -o /dev/null -w '%{http_code}' -G "$url" --data-urlencode 'query=ASK { ?s ?p ?o }')
check "the server answers the next query" 200 "$code"

py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3  # Debian's, where python3-rdflib installs
if "$py" -c 'import rdflib' 2> /dev/null; then
  out=$("$py" - "$rw" << 'PY'
import sys
from rdflib.plugins.stores.sparqlstore import SPARQLStore
store = SPARQLStore(sys.argv[1], returnFormat="json")
rows = list(store.query("PREFIX ex: <http://ex.org/> SELECT ?x ?r WHERE { ?x ex:radius ?r }"))
print(len(rows), rows[0][0])
PY
)
  check "rdflib's SPARQLStore reads the endpoint" "1 http://ex.org/z" "$out"
else
  echo "SKIP: rdflib (python3-rdflib) is not installed"
fi

kill -TERM "$rwPid"
wait "$rwPid"
check "SIGTERM stops the server with status 0" 0 "$?"
finish
